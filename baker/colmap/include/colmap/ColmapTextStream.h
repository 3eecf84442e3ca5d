#pragma once
// A COLMAP text model written as it is made, for a model too large to hold (a synthetic
// capture of thousands of views): the cameras and images (poses, names) are given first,
// then the points one at a time in ascending id order, each with its track's pixels. Each
// observation's index in its image is the number of observations added to that image
// before it, as if the points had been appended to a Model (pushing onto each image's
// observations) and the Model written with writeTextModel: the bytes are the same. What is
// held is a small record per image; points3D.txt's lines go to a temporary file until the
// totals its header needs are known, and the observations to an external sort by image
// (ObservationSort.h) that images.txt is written from. Each file is written atomically.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "colmap/ColmapModel.h"
#include "colmap/ObservationSort.h"
#include "colmap/SpillFile.h"
#include "tessera/core/Result.h"

namespace tessera::colmap {

class TextModelStream {
public:
    struct TrackPixel {
        uint32_t imageId = 0;
        Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    };

    // `frame`: the model's cameras and images, without points or observations (checked as
    // writeTextModel checks a model: cameras, image names). `dir` is created if missing;
    // the temporary files are made in it. `sortBucketBytes`: ObservationSort's bound.
    static Result<TextModelStream> create(
        Model frame, const std::filesystem::path& dir,
        uint64_t sortBucketBytes = ObservationSort::kDefaultBucketBytes);

    // A point with id above the last one's, seen at `track` (images of the frame).
    Status addPoint(uint64_t id, const Eigen::Vector3d& position,
                    const std::array<uint8_t, 3>& colour, double error,
                    std::span<const TrackPixel> track);

    // Writes cameras.txt, images.txt and points3D.txt.
    Status finish();

    size_t points() const { return m_points; }
    uint64_t observations() const { return m_sort.total(); }

private:
    TextModelStream(Model frame, std::filesystem::path dir, SpillFile pointLines,
                    ObservationSort sort);
    Result<size_t> imageIndex(uint32_t imageId, uint64_t pointId) const;
    Status writeImages();
    Status writePoints();

    Model m_frame;
    std::filesystem::path m_dir;
    std::vector<uint32_t> m_imageIds;  // the frame's, ascending: an image's index is its place
    SpillFile m_pointLines;            // points3D.txt without its header
    ObservationSort m_sort;
    std::string m_line;
    uint64_t m_lastId = 0;
    size_t m_points = 0;
};

}  // namespace tessera::colmap

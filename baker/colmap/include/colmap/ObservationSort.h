#pragma once
// An external counting sort of a model's observations by image, for a writer that learns
// them point by point but writes them image by image (COLMAP's images.txt). The records are
// appended in any order of images; each image's come back in the order they were appended.
// Memory is bounded whatever the number of records: the images are cut into buckets
// (consecutive images, a fixed number of bytes of records each, or one image alone), the
// records are scattered once into their bucket's range of a second file through small
// per-bucket buffers, and a bucket at a time is read back and counting-sorted in memory.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "colmap/SpillFile.h"
#include "tessera/core/Result.h"

namespace tessera::colmap {

struct ObservationRecord {
    uint32_t image = 0;  // index of the image (0-based, the writer's order)
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    uint64_t point3DId = 0;
};

class ObservationSort {
public:
    // The records of a bucket held at once when it is sorted, on disk (decoded, a seventh
    // more).
    static constexpr uint64_t kDefaultBucketBytes = uint64_t{16} << 20;

    // The records go to a temporary file in `folder`; `what` names it in errors.
    static Result<ObservationSort> create(size_t images, const std::filesystem::path& folder,
                                          std::string what,
                                          uint64_t bucketBytes = kDefaultBucketBytes);

    // Appends one record (its image below the count given to create).
    Status add(const ObservationRecord& record);
    size_t images() const { return m_counts.size(); }
    uint64_t count(size_t image) const { return m_counts[image]; }
    uint64_t total() const { return m_total; }

    // After the last add: hands every image's records to `sink`, image by image in index
    // order, each image's in the order they were added, in one or more spans (none for an
    // image without records). The sort's files are gone when it returns.
    using Sink = std::function<Status(size_t image, std::span<const ObservationRecord>)>;
    Status finish(const Sink& sink);

private:
    struct Bucket {
        size_t firstImage = 0, endImage = 0;
        uint64_t firstRecord = 0, records = 0;  // its range in the sorted file
    };
    ObservationSort(SpillFile records, size_t images, std::filesystem::path folder,
                    std::string what, uint64_t bucketRecords);
    std::vector<Bucket> makeBuckets() const;
    Result<SpillFile> scatter(const std::vector<Bucket>& buckets);
    Status readBucket(SpillFile& sorted, const Bucket& bucket, const Sink& sink);

    SpillFile m_records;
    std::filesystem::path m_folder;
    std::string m_what;
    std::vector<uint64_t> m_counts;
    uint64_t m_total = 0;
    uint64_t m_bucketRecords = 1;
};

}  // namespace tessera::colmap

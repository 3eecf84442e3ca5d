#include "colmap/ColmapTextStream.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "ColmapTextFormat.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

// Text is handed to the output file in pieces of about this size.
constexpr size_t kFlushBytes = size_t{1} << 20;
constexpr size_t kCopyBytes = size_t{4} << 20;

Status writeText(AtomicFile& file, std::string& text) {
    TESSERA_CHECK(file.write(std::as_bytes(std::span(text))));
    text.clear();
    return {};
}

}  // namespace

Result<TextModelStream> TextModelStream::create(Model frame, const fs::path& dir,
                                                uint64_t sortBucketBytes) {
    const bool empty = frame.points.empty() &&
                       std::all_of(frame.images.begin(), frame.images.end(), [](const auto& image) {
                           return image.second.observations.empty();
                       });
    if (!empty)
        return makeError("{}: a streamed model starts without points or observations",
                         dir.string());
    TESSERA_CHECK(validateModel(frame, dir.string()));
    TESSERA_CHECK(text::checkNames(frame, dir));
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot create folder: {}", dir.string(), ec.message());
    TESSERA_TRY(
        SpillFile lines,
        SpillFile::create(dir, fmt::format("the lines of {}", (dir / "points3D.txt").string())));
    TESSERA_TRY(
        ObservationSort sort,
        ObservationSort::create(
            frame.images.size(), dir,
            fmt::format("the observations of {}", (dir / "images.txt").string()), sortBucketBytes));
    return TextModelStream(std::move(frame), dir, std::move(lines), std::move(sort));
}

TextModelStream::TextModelStream(Model frame, fs::path dir, SpillFile pointLines,
                                 ObservationSort sort)
    : m_frame(std::move(frame)),
      m_dir(std::move(dir)),
      m_pointLines(std::move(pointLines)),
      m_sort(std::move(sort)) {
    for (const auto& [id, image] : m_frame.images) m_imageIds.push_back(id);
}

Result<size_t> TextModelStream::imageIndex(uint32_t imageId, uint64_t pointId) const {
    const auto it = std::lower_bound(m_imageIds.begin(), m_imageIds.end(), imageId);
    if (it == m_imageIds.end() || *it != imageId)
        return makeError("{}: point {} is seen by image {}, which is not in the model",
                         (m_dir / "points3D.txt").string(), pointId, imageId);
    const size_t index = static_cast<size_t>(it - m_imageIds.begin());
    if (m_sort.count(index) >= std::numeric_limits<uint32_t>::max())
        return makeError("{}: image {} has more observations than POINT2D_IDX can count",
                         (m_dir / "images.txt").string(), imageId);
    return index;
}

Status TextModelStream::addPoint(uint64_t id, const Eigen::Vector3d& position,
                                 const std::array<uint8_t, 3>& colour, double error,
                                 std::span<const TrackPixel> track) {
    if (id <= m_lastId || id == kInvalidPoint3D)
        return makeError("{}: point {} after point {}: the ids must ascend",
                         (m_dir / "points3D.txt").string(), id, m_lastId);
    // Every image is checked before anything is added, so that an error adds nothing.
    for (const TrackPixel& pixel : track) TESSERA_CHECK(imageIndex(pixel.imageId, id));
    m_line.clear();
    text::appendPoint(m_line, id, position, colour, error);
    for (const TrackPixel& pixel : track) {
        const size_t index = *imageIndex(pixel.imageId, id);
        // Its index in the image: the image's observations added before it.
        text::appendTrackElement(m_line, pixel.imageId, static_cast<uint32_t>(m_sort.count(index)));
        TESSERA_CHECK(m_sort.add({static_cast<uint32_t>(index), pixel.xy, id}));
    }
    m_line += '\n';
    TESSERA_CHECK(m_pointLines.append(m_line));
    m_lastId = id;
    ++m_points;
    return {};
}

// The images in id order, each with its observations in the order they were added.
Status TextModelStream::writeImages() {
    std::vector<std::pair<uint32_t, const Image*>> images;
    for (const auto& [id, image] : m_frame.images) images.emplace_back(id, &image);
    TESSERA_TRY(AtomicFile file, AtomicFile::create(m_dir / "images.txt"));
    std::string out;
    text::appendImagesHeader(out, images.size(), m_sort.total());
    size_t posed = 0;   // images whose pose line is written
    bool first = true;  // the last posed image has no observation on its line yet
    // Writes the pose lines up to `image`'s, closing the observation line of each before.
    auto poseUpTo = [&](size_t image) {
        for (; posed <= image; ++posed) {
            if (posed > 0) out += '\n';
            text::appendImagePose(out, images[posed].first, *images[posed].second);
            first = true;
        }
    };
    auto write = [&](size_t image, std::span<const ObservationRecord> records) -> Status {
        poseUpTo(image);
        for (const ObservationRecord& r : records) {
            text::appendObservation(out, first, r.xy, r.point3DId);
            first = false;
            if (out.size() >= kFlushBytes) TESSERA_CHECK(writeText(file, out));
        }
        return {};
    };
    TESSERA_CHECK(m_sort.finish(write));
    if (!images.empty()) {
        poseUpTo(images.size() - 1);
        out += '\n';
    }
    TESSERA_CHECK(writeText(file, out));
    return file.commit();
}

// The header, now that the totals are known, then the lines kept in the temporary file.
Status TextModelStream::writePoints() {
    TESSERA_TRY(AtomicFile file, AtomicFile::create(m_dir / "points3D.txt"));
    std::string header;
    text::appendPointsHeader(header, m_points, m_sort.total());
    TESSERA_CHECK(writeText(file, header));
    std::vector<std::byte> block;
    for (uint64_t done = 0; done < m_pointLines.size();) {
        block.resize(
            static_cast<size_t>(std::min<uint64_t>(kCopyBytes, m_pointLines.size() - done)));
        TESSERA_CHECK(m_pointLines.readAt(done, block));
        TESSERA_CHECK(file.write(block));
        done += block.size();
    }
    return file.commit();
}

Status TextModelStream::finish() {
    TESSERA_CHECK(writeTextFileAtomic(m_dir / "cameras.txt", text::camerasText(m_frame)));
    TESSERA_CHECK(writeImages());
    return writePoints();
}

}  // namespace tessera::colmap

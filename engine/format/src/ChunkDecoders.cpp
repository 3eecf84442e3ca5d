// PackageReader's typed decoders: each takes a chunk's verified bytes, copies the layout
// out of them and checks the content (finite values, ids and indices in range) before
// returning it.
#include <cmath>
#include <cstring>

#include "ChunkCodecs.h"
#include "tessera/core/ByteReader.h"
#include "tessera/format/PackageReader.h"

namespace tessera::format {
namespace {

bool finite(std::span<const float> values) {
    for (float v : values)
        if (!std::isfinite(v)) return false;
    return true;
}
bool finite(std::span<const double> values) {
    for (double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}
template <class T, size_t N>
std::span<const T> flat(const std::array<std::array<T, 3>, N>& values) {
    return {values[0].data(), N * 3};
}

bool validImageSize(uint32_t width, uint32_t height) {
    return width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide;
}

// Copies `count` records of T out of raw bytes whose size the TOC check has tied to count.
template <class T>
std::vector<T> copyRecords(std::span<const std::byte> raw, uint64_t count) {
    std::vector<T> out(count);
    if (count > 0) std::memcpy(out.data(), raw.data(), count * sizeof(T));
    return out;
}

// 1.0 records: three labels where 1.1 has four. Read into the 1.1 types with MESH absent
// (no likelihood, no superpixels).
constexpr float kAbsentLog = -3.4e38f;  // what the baker stores for an impossible label

template <class T>
T recordAt(std::span<const std::byte> raw, size_t i, size_t stride) {
    T out;
    std::memcpy(&out, raw.data() + i * stride, sizeof(T));
    return out;
}

std::vector<SuperpixelRecord> superpixelRecords(std::span<const std::byte> raw, uint64_t count,
                                                uint32_t stride) {
    if (stride == sizeof(SuperpixelRecord)) return copyRecords<SuperpixelRecord>(raw, count);
    // 1.0: everything up to the likelihoods, three of them, then `reserved`.
    constexpr size_t head = offsetof(SuperpixelRecord, likelihood);
    std::vector<SuperpixelRecord> out(count);
    for (size_t i = 0; i < count; ++i) {
        SuperpixelRecord& r = out[i];
        std::memcpy(&r, raw.data() + i * stride, head);
        std::memcpy(r.likelihood.data(), raw.data() + i * stride + head, kLabelCount10 * sizeof(LabelLikelihood));
        r.likelihood[kLabelCount10] = {0, 0, kAbsentLog};
        r.photoError = {};  // not evaluated
    }
    return out;
}

std::vector<LikelihoodTerm> likelihoodRecords(std::span<const std::byte> raw, uint64_t count,
                                              uint32_t stride) {
    if (stride == sizeof(LikelihoodTerm)) return copyRecords<LikelihoodTerm>(raw, count);
    struct Term10 {
        uint32_t superpixel, targetView;
        std::array<float, kLabelCount10> logGeom, logPhoto;
    };
    static_assert(sizeof(Term10) == kLikelihoodTermSize10);
    std::vector<LikelihoodTerm> out(count);
    for (size_t i = 0; i < count; ++i) {
        const auto t = recordAt<Term10>(raw, i, stride);
        out[i] = {t.superpixel, t.targetView, {t.logGeom[0], t.logGeom[1], t.logGeom[2], 0},
                  {t.logPhoto[0], t.logPhoto[1], t.logPhoto[2], 0}};
    }
    return out;
}

std::vector<ViewLabelCounts> countRecords(std::span<const std::byte> raw, uint64_t count,
                                          uint32_t stride) {
    if (stride == sizeof(ViewLabelCounts)) return copyRecords<ViewLabelCounts>(raw, count);
    struct Counts10 {
        uint32_t view;
        std::array<uint32_t, kLabelCount10> counts;
    };
    static_assert(sizeof(Counts10) == kViewLabelCountsSize10);
    std::vector<ViewLabelCounts> out(count);
    for (size_t i = 0; i < count; ++i) {
        const auto c = recordAt<Counts10>(raw, i, stride);
        out[i] = {c.view, {c.counts[0], c.counts[1], c.counts[2], 0}};
    }
    return out;
}

}  // namespace

Result<nlohmann::json> PackageReader::metadata() const {
    TESSERA_TRY(const size_t index, require(ChunkType::Metadata, kSceneLevel));
    TESSERA_TRY(auto stored, storedBytes(index));
    nlohmann::json json = nlohmann::json::parse(
        reinterpret_cast<const char*>(stored.data()),
        reinterpret_cast<const char*>(stored.data()) + stored.size(), nullptr, false);
    if (json.is_discarded()) return chunkError(index, "metadata is not valid JSON");
    if (!json.is_object()) return chunkError(index, "metadata is not a JSON object");
    return json;
}

Result<CameraRecord> PackageReader::camera(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::Camera, view));
    TESSERA_TRY(auto stored, storedBytes(index));
    ByteReader in(stored, "camera");
    TESSERA_TRY(const auto h, in.read<CameraHeader>());
    if (h.nameLength > kMaxNameLength || h.nameLength != in.remaining())
        return chunkError(index, fmt::format("name length {} does not match the {} bytes left",
                                             h.nameLength, in.remaining()));
    if (!validImageSize(h.width, h.height))
        return chunkError(index, fmt::format("image size {}x{} is invalid", h.width, h.height));
    const std::array<double, 4> intrinsics{h.fx, h.fy, h.cx, h.cy};
    if (!finite(intrinsics) || !finite(h.rotation) || !finite(h.translation))
        return chunkError(index, "non-finite intrinsics or pose");
    if (!(h.fx > 0) || !(h.fy > 0)) return chunkError(index, "focal length is not positive");
    const double norm = std::sqrt(h.rotation[0] * h.rotation[0] + h.rotation[1] * h.rotation[1] +
                                  h.rotation[2] * h.rotation[2] + h.rotation[3] * h.rotation[3]);
    if (std::abs(norm - 1.0) > 1e-3)
        return chunkError(index, fmt::format("rotation quaternion has norm {}", norm));
    CameraRecord camera;
    TESSERA_TRY(auto nameBytes, in.take(h.nameLength));
    camera.name.assign(reinterpret_cast<const char*>(nameBytes.data()), nameBytes.size());
    camera.width = h.width;
    camera.height = h.height;
    camera.fx = h.fx;
    camera.fy = h.fy;
    camera.cx = h.cx;
    camera.cy = h.cy;
    camera.rotation = h.rotation;
    camera.translation = h.translation;
    return camera;
}

Result<ColourImage> PackageReader::colourImage(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::ColourImage, view));
    TESSERA_TRY(auto stored, storedBytes(index));
    ImageHeader h;
    std::memcpy(&h, stored.data(), sizeof(h));  // size >= header checked at open
    if (!validImageSize(h.width, h.height))
        return chunkError(index, fmt::format("image size {}x{} is invalid", h.width, h.height));
    ColourImage image;
    image.codec = m_entries[index].codec == static_cast<uint32_t>(Codec::Png) ? ImageCodec::Png
                                                                              : ImageCodec::Jpeg;
    image.width = h.width;
    image.height = h.height;
    const auto body = stored.subspan(sizeof(ImageHeader));
    // Cheap signature check so a mislabelled chunk fails here, not in the image decoder.
    const bool jpeg = body.size() >= 2 && body[0] == std::byte{0xFF} && body[1] == std::byte{0xD8};
    const bool png = body.size() >= 8 && body[0] == std::byte{0x89} && body[1] == std::byte{'P'};
    if (image.codec == ImageCodec::Jpeg ? !jpeg : !png)
        return chunkError(index, "image bytes do not start with the codec's signature");
    image.bytes.assign(body.begin(), body.end());
    return image;
}

Result<LabelMap> PackageReader::labelMap(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::LabelMap, view));
    const TocEntry& e = m_entries[index];
    TESSERA_TRY(auto raw, rawBytes(index));
    ImageHeader h;
    std::memcpy(&h, raw.data(), sizeof(h));  // raw size = header + count * 4 checked at open
    if (!validImageSize(h.width, h.height) || uint64_t{h.width} * h.height != e.elementCount)
        return chunkError(index, fmt::format("label map size {}x{} does not match {} ids", h.width,
                                             h.height, e.elementCount));
    LabelMap map;
    map.width = h.width;
    map.height = h.height;
    map.ids = copyRecords<uint32_t>(std::span(raw).subspan(sizeof(ImageHeader)), e.elementCount);
    if (const auto count = superpixelCount(view))
        for (size_t i = 0; i < map.ids.size(); ++i)
            if (map.ids[i] >= *count)
                return chunkError(index, fmt::format("pixel {} has superpixel id {} >= {}", i,
                                                     map.ids[i], *count));
    return map;
}

Result<std::vector<SuperpixelRecord>> PackageReader::superpixels(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::Superpixels, view));
    TESSERA_TRY(auto stored, storedBytes(index));
    auto records = superpixelRecords(stored, m_entries[index].elementCount, m_entries[index].elementStride);
    TESSERA_TRY(const auto cam, camera(view));
    for (size_t i = 0; i < records.size(); ++i) {
        const SuperpixelRecord& r = records[i];
        auto fail = [&](std::string_view what) {
            return chunkError(index, fmt::format("superpixel {}: {}", i, what));
        };
        if (r.id != i) return fail(fmt::format("id {} (ids must equal the record index)", r.id));
        if (r.x0 < 0 || r.y0 < 0 || r.x0 >= r.x1 || r.y0 >= r.y1 ||
            r.x1 > static_cast<int64_t>(cam.width) || r.y1 > static_cast<int64_t>(cam.height))
            return fail(
                fmt::format("bounding box [{},{})x[{},{}) is empty or outside the "
                            "{}x{} image",
                            r.x0, r.x1, r.y0, r.y1, cam.width, cam.height));
        if (r.pixelCount > uint64_t(r.x1 - r.x0) * uint64_t(r.y1 - r.y0))
            return fail("pixel count exceeds its bounding box");
        const std::array<float, 3> scalars{r.fplanDepth, r.planInlierRatio, 0.0f};
        std::array<float, 3 * kLabelCount> likelihood{};
        for (uint32_t l = 0; l < kLabelCount; ++l) {
            likelihood[l * 3] = r.likelihood[l].logGeom;
            likelihood[l * 3 + 1] = r.likelihood[l].logPhoto;
            likelihood[l * 3 + 2] = r.likelihood[l].logPosterior;
        }
        if (!finite(scalars) || !finite(flat(r.fplanQuad)) || !finite(flat(r.planQuad)) ||
            !finite(r.planPlane) || !finite(likelihood))
            return fail("non-finite value");
    }
    return records;
}

Result<std::vector<uint8_t>> PackageReader::labels(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::Labels, view));
    TESSERA_TRY(auto stored, storedBytes(index));
    auto labels = copyRecords<uint8_t>(stored, m_entries[index].elementCount);
    if (const auto count = superpixelCount(view); count && *count != labels.size())
        return chunkError(index,
                          fmt::format("{} labels for {} superpixels", labels.size(), *count));
    for (size_t i = 0; i < labels.size(); ++i)
        if (labels[i] >= kLabelCount)
            return chunkError(
                index, fmt::format("superpixel {} has label {} (not 0 to {})", i, labels[i], kLabelCount - 1));
    return labels;
}

Result<std::vector<DepthSample>> PackageReader::depthSamples(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::DepthSamples, view));
    TESSERA_TRY(auto raw, rawBytes(index));
    auto samples = copyRecords<DepthSample>(raw, m_entries[index].elementCount);
    const uint64_t count = superpixelCount(view).value_or(0);
    for (size_t i = 0; i < samples.size(); ++i) {
        const DepthSample& s = samples[i];
        const std::array<float, 3> values{s.x, s.y, s.depth};
        if (!finite(values) || !(s.depth > 0))
            return chunkError(index, fmt::format("sample {}: non-finite or non-positive depth", i));
        if (s.superpixel >= count)
            return chunkError(
                index, fmt::format("sample {}: superpixel {} >= {}", i, s.superpixel, count));
    }
    return samples;
}

Result<WarpMeshes> PackageReader::warpMeshes(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::WarpMeshes, view));
    const TocEntry& e = m_entries[index];
    TESSERA_TRY(auto stored, storedBytes(index));
    ByteReader in(stored, "warp meshes");
    auto header = in.read<WarpMeshHeader>();
    if (!header) return chunkError(index, header.error().message);
    const WarpMeshHeader h = header.value();
    const uint64_t expectedRaw = sizeof(WarpMeshHeader) + uint64_t{h.rangeCount} * 20 +
                                 uint64_t{h.vertexCount} * 8 + uint64_t{h.triangleCount} * 12;
    if (h.rangeCount != e.elementCount || expectedRaw != e.rawSize)
        return chunkError(index, "mesh header does not match the table of contents entry");
    auto rangeBytes = in.take(uint64_t{h.rangeCount} * sizeof(WarpMeshRange));
    if (!rangeBytes) return chunkError(index, rangeBytes.error().message);
    WarpMeshes meshes;
    meshes.ranges = copyRecords<WarpMeshRange>(rangeBytes.value(), h.rangeCount);
    const uint64_t count = superpixelCount(view).value_or(0);
    for (size_t i = 0; i < meshes.ranges.size(); ++i) {
        const WarpMeshRange& r = meshes.ranges[i];
        if (r.superpixel >= count || !rangeInside(r.firstVertex, r.vertexCount, h.vertexCount) ||
            !rangeInside(r.firstTriangle, r.triangleCount, h.triangleCount))
            return chunkError(
                index, fmt::format("range {} (superpixel {}) is out of bounds", i, r.superpixel));
    }
    auto mesh = detail::dracoDecode(stored.subspan(in.offset()), h.vertexCount, h.triangleCount);
    if (!mesh) return chunkError(index, mesh.error().message);
    meshes.vertices = std::move(mesh->vertices);
    meshes.triangles = std::move(mesh->triangles);
    for (const WarpMeshRange& r : meshes.ranges)
        for (uint32_t t = r.firstTriangle; t < r.firstTriangle + r.triangleCount; ++t)
            for (uint32_t v : meshes.triangles[t])
                if (v < r.firstVertex || v - r.firstVertex >= r.vertexCount)
                    return chunkError(index, fmt::format("triangle {} of superpixel {} uses "
                                                         "vertex {} outside its range",
                                                         t, r.superpixel, v));
    return meshes;
}

Result<std::vector<LikelihoodTerm>> PackageReader::likelihoodTerms(uint32_t view) const {
    TESSERA_TRY(const size_t index, require(ChunkType::LikelihoodTerms, view));
    return likelihoodTermsAt(index, viewCount());
}

Result<std::vector<LikelihoodTerm>> PackageReader::likelihoodTermsAt(size_t index,
                                                                      uint32_t targetViews) const {
    if (index >= m_entries.size()) return makeError("{}: chunk {} does not exist", m_name, index);
    const TocEntry& e = m_entries[index];
    // Checked at open for a LIKELIHOOD_TERMS chunk; not for a chunk of another type.
    if (e.view == kSceneLevel || e.codec != static_cast<uint32_t>(Codec::Zstd) ||
        (e.elementStride != sizeof(LikelihoodTerm) &&
         !(m_header.minor == 0 && e.elementStride == kLikelihoodTermSize10)) ||
        e.elementCount > e.rawSize / e.elementStride || e.rawSize != e.elementCount * e.elementStride)
        return chunkError(index, "not a chunk of likelihood terms (view, codec, stride or size)");
    TESSERA_TRY(auto raw, rawBytes(index));
    auto terms = likelihoodRecords(raw, e.elementCount, e.elementStride);
    const uint64_t count = superpixelCount(e.view).value_or(0);
    for (size_t i = 0; i < terms.size(); ++i) {
        const LikelihoodTerm& t = terms[i];
        if (t.superpixel >= count || t.targetView >= targetViews || !finite(t.logGeom) ||
            !finite(t.logPhoto))
            return chunkError(index, fmt::format("term {}: superpixel {} or target view {} out "
                                                 "of range, or a non-finite value",
                                                 i, t.superpixel, t.targetView));
    }
    return terms;
}

Result<LabelStatistics> PackageReader::labelStatistics() const {
    TESSERA_TRY(const size_t index, require(ChunkType::LabelStatistics, kSceneLevel));
    TESSERA_TRY(auto stored, storedBytes(index));
    auto stats = countRecords(stored, m_entries[index].elementCount, m_entries[index].elementStride);
    for (const ViewLabelCounts& s : stats)
        if (s.view >= viewCount())
            return chunkError(
                index, fmt::format("statistics for view {} >= view count {}", s.view, viewCount()));
    return stats;
}

Result<std::optional<DepthMeshes>> PackageReader::depthMeshes(uint32_t view) const {
    if (view >= viewCount()) return makeError("{}: view {} does not exist ({} views)", m_name, view, viewCount());
    const auto index = find(ChunkType::DepthMeshes, view);
    if (!index) return std::optional<DepthMeshes>{};  // a 1.0 package, or a view without meshes
    const TocEntry& e = m_entries[*index];
    TESSERA_TRY(auto raw, rawBytes(*index));
    ByteReader in(raw, "depth meshes");
    auto header = in.read<DepthMeshHeader>();
    if (!header) return chunkError(*index, header.error().message);
    const DepthMeshHeader h = header.value();
    const uint64_t expectedRaw = sizeof(DepthMeshHeader) + uint64_t{h.meshCount} * sizeof(DepthMeshRecord) +
                                 uint64_t{h.depthCount} * sizeof(float);
    if (h.meshCount != e.elementCount || expectedRaw != e.rawSize)
        return chunkError(*index, "depth mesh header does not match the table of contents entry");
    if (!(std::isfinite(h.cellSize) && h.cellSize >= 0.5f && h.cellSize <= 1024.0f))
        return chunkError(*index, fmt::format("cell size {} is not in [0.5, 1024] pixels", h.cellSize));
    DepthMeshes meshes;
    meshes.cellSize = h.cellSize;
    TESSERA_TRY(auto recordBytes, in.take(uint64_t{h.meshCount} * sizeof(DepthMeshRecord)));
    meshes.meshes = copyRecords<DepthMeshRecord>(recordBytes, h.meshCount);
    TESSERA_TRY(auto depthBytes, in.take(uint64_t{h.depthCount} * sizeof(float)));
    meshes.depths = copyRecords<float>(depthBytes, h.depthCount);
    for (size_t i = 0; i < meshes.depths.size(); ++i)
        if (!(std::isfinite(meshes.depths[i]) && meshes.depths[i] > 0))
            return chunkError(*index, fmt::format("depth {} is {} (not finite and positive)", i, meshes.depths[i]));
    TESSERA_TRY(const auto cam, camera(view));
    const uint64_t count = superpixelCount(view).value_or(0);
    uint32_t previous = 0;
    for (size_t i = 0; i < meshes.meshes.size(); ++i) {
        const DepthMeshRecord& m = meshes.meshes[i];
        auto fail = [&](std::string_view what) {
            return chunkError(*index, fmt::format("mesh {} (superpixel {}): {}", i, m.superpixel, what));
        };
        if (m.superpixel >= count) return fail(fmt::format("superpixel id >= {}", count));
        if (i > 0 && m.superpixel <= previous) return fail("meshes are not sorted by superpixel");
        previous = m.superpixel;
        if (m.cols == 0 || m.rows == 0 || m.cols > kMaxDepthMeshCells || m.rows > kMaxDepthMeshCells)
            return fail(fmt::format("{}x{} cells (1 to {} per side)", m.cols, m.rows, kMaxDepthMeshCells));
        // The grid must overlap the image: a vertex beyond it by more than a cell is hostile.
        const double x1 = m.x0 + double(m.cols) * h.cellSize, y1 = m.y0 + double(m.rows) * h.cellSize;
        if (m.x0 < -h.cellSize || m.y0 < -h.cellSize || x1 > cam.width + 2.0 * h.cellSize ||
            y1 > cam.height + 2.0 * h.cellSize)
            return fail(fmt::format("grid [{},{})x[{},{}) lies outside the {}x{} image", m.x0, x1, m.y0, y1,
                                    cam.width, cam.height));
        if (!rangeInside(m.firstDepth, uint64_t{m.cols + 1} * (m.rows + 1), h.depthCount))
            return fail("its depths lie outside the chunk");
    }
    return std::optional<DepthMeshes>(std::move(meshes));
}

}  // namespace tessera::format

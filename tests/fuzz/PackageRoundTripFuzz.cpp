// libFuzzer target for the package writer -> reader round trip, structure-aware: the sample
// package of the format tests is written and decoded once; each input is a script of edits
// to the decoded values (FuzzedDataProvider picks a view, a chunk and a field, and the new
// bytes), the edited scene is written again with PackageWriter and read back.
// The writer may refuse content and the reader may reject what the writer accepted (the
// reader is the validator), but neither may crash, and whatever the reader accepts must be
// what was written: bitwise for the plain chunks, within Draco's quantisation for the warp
// mesh positions. A mismatch aborts with what differs.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "format/SamplePackage.h"
#include "tessera/format/PackageReader.h"

using namespace tessera;
using namespace tessera::format;

namespace {

struct Scene {
    nlohmann::json metadata;
    std::vector<ViewContent> views;
    std::optional<LabelStatistics> statistics;
};

// Decodes every chunk the reader knows; nullopt (with the error printed when `loud`) when
// any of them fails.
std::optional<Scene> decode(const PackageReader& reader, bool loud) {
    auto fail = [&](const Error& e) -> std::optional<Scene> {
        if (loud) std::fprintf(stderr, "read back: %s\n", e.message.c_str());
        return std::nullopt;
    };
    Scene scene;
    if (reader.has(ChunkType::Metadata, kSceneLevel)) {
        auto m = reader.metadata();
        if (!m) return fail(m.error());
        scene.metadata = *m;
    }
    if (reader.has(ChunkType::LabelStatistics, kSceneLevel)) {
        auto s = reader.labelStatistics();
        if (!s) return fail(s.error());
        scene.statistics = *s;
    }
    for (uint32_t v = 0; v < reader.viewCount(); ++v) {
        ViewContent view;
        auto camera = reader.camera(v);
        if (!camera) return fail(camera.error());
        view.camera = *camera;
        // Each optional chunk: decoded when present.
        auto take = [&](ChunkType type, auto&& get, auto& into) -> bool {
            if (!reader.has(type, v)) return true;
            auto value = get();
            if (!value) {
                fail(value.error());
                return false;
            }
            into = std::move(*value);
            return true;
        };
        if (!take(ChunkType::ColourImage, [&] { return reader.colourImage(v); }, view.image) ||
            !take(ChunkType::LabelMap, [&] { return reader.labelMap(v); }, view.labelMap) ||
            !take(ChunkType::Superpixels, [&] { return reader.superpixels(v); }, view.superpixels) ||
            !take(ChunkType::Labels, [&] { return reader.labels(v); }, view.labels) ||
            !take(ChunkType::DepthSamples, [&] { return reader.depthSamples(v); }, view.depthSamples) ||
            !take(ChunkType::WarpMeshes, [&] { return reader.warpMeshes(v); }, view.warpMeshes) ||
            !take(ChunkType::LikelihoodTerms, [&] { return reader.likelihoodTerms(v); },
                  view.likelihoodTerms))
            return std::nullopt;
        scene.views.push_back(std::move(view));
    }
    return scene;
}

const Scene& baseScene() {
    static const Scene scene = [] {
        auto bytes = testing::sampleWriter().serialize();
        auto reader = PackageReader::fromBytes(std::move(bytes).value(), "sample.tpk");
        if (!reader) std::abort();
        auto decoded = decode(*reader, true);
        if (!decoded) std::abort();
        return *decoded;
    }();
    return scene;
}

// Overwrites a few bytes of one element of a vector of records (or resizes it).
template <class T>
void editRecords(std::vector<T>& records, FuzzedDataProvider& in) {
    static_assert(std::is_trivially_copyable_v<T>);
    switch (in.ConsumeIntegralInRange(0, 3)) {
        case 0: records.resize(in.ConsumeIntegralInRange<size_t>(0, 2 * records.size() + 2)); break;
        case 1:
            if (!records.empty()) records.erase(records.begin() + in.ConsumeIntegralInRange<size_t>(0, records.size() - 1));
            break;
        default: {
            if (records.empty()) return;
            T& r = records[in.ConsumeIntegralInRange<size_t>(0, records.size() - 1)];
            const size_t at = in.ConsumeIntegralInRange<size_t>(0, sizeof(T) - 1);
            const auto bytes = in.ConsumeBytes<uint8_t>(in.ConsumeIntegralInRange<size_t>(1, 8));
            if (bytes.empty()) return;
            std::memcpy(reinterpret_cast<unsigned char*>(&r) + at, bytes.data(),
                        std::min(bytes.size(), sizeof(T) - at));
        }
    }
}

template <class T>
void editOptional(std::optional<T>& value, FuzzedDataProvider& in, auto&& edit) {
    if (in.ConsumeIntegralInRange(0, 7) == 0) {
        value.reset();
        return;
    }
    if (!value) value.emplace();
    edit(*value);
}

double anyDouble(FuzzedDataProvider& in) {
    const auto bits = in.ConsumeIntegral<uint64_t>();
    double d;
    std::memcpy(&d, &bits, 8);
    return d;
}

void editView(ViewContent& view, FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange(0, 8)) {
        case 0: {
            CameraRecord& c = view.camera;
            switch (in.ConsumeIntegralInRange(0, 4)) {
                case 0: c.name = in.ConsumeRandomLengthString(300); break;
                case 1: c.width = in.ConsumeIntegral<uint32_t>(); break;
                case 2: c.height = in.ConsumeIntegral<uint32_t>(); break;
                case 3: c.fx = anyDouble(in); break;
                default: c.rotation[in.ConsumeIntegralInRange(0, 3)] = anyDouble(in); break;
            }
            break;
        }
        case 1:
            editOptional(view.image, in, [&](ColourImage& image) {
                switch (in.ConsumeIntegralInRange(0, 3)) {
                    case 0: image.codec = in.ConsumeBool() ? ImageCodec::Png : ImageCodec::Jpeg; break;
                    case 1: image.width = in.ConsumeIntegral<uint32_t>(); break;
                    case 2: image.height = in.ConsumeIntegral<uint32_t>(); break;
                    default: editRecords(image.bytes, in); break;
                }
            });
            break;
        case 2:
            editOptional(view.labelMap, in, [&](LabelMap& map) {
                switch (in.ConsumeIntegralInRange(0, 2)) {
                    case 0: map.width = in.ConsumeIntegralInRange<uint32_t>(0, 64); break;
                    case 1: map.height = in.ConsumeIntegralInRange<uint32_t>(0, 64); break;
                    default: editRecords(map.ids, in); break;
                }
            });
            break;
        case 3: editOptional(view.superpixels, in, [&](auto& v) { editRecords(v, in); }); break;
        case 4: editOptional(view.labels, in, [&](auto& v) { editRecords(v, in); }); break;
        case 5: editOptional(view.depthSamples, in, [&](auto& v) { editRecords(v, in); }); break;
        case 6:
            editOptional(view.warpMeshes, in, [&](WarpMeshes& m) {
                switch (in.ConsumeIntegralInRange(0, 2)) {
                    case 0: editRecords(m.vertices, in); break;
                    case 1: editRecords(m.triangles, in); break;
                    default: editRecords(m.ranges, in); break;
                }
            });
            break;
        case 7: editOptional(view.likelihoodTerms, in, [&](auto& v) { editRecords(v, in); }); break;
        default: break;
    }
}

void editScene(Scene& scene, FuzzedDataProvider& in) {
    while (in.remaining_bytes() > 0) {
        switch (in.ConsumeIntegralInRange(0, 7)) {
            case 0:
                scene.metadata[in.ConsumeRandomLengthString(16)] = in.ConsumeRandomLengthString(32);
                break;
            case 1: editOptional(scene.statistics, in, [&](auto& s) { editRecords(s, in); }); break;
            case 2:  // duplicate or drop a view
                if (in.ConsumeBool() && scene.views.size() < 6)
                    scene.views.push_back(scene.views[in.ConsumeIntegralInRange<size_t>(0, scene.views.size() - 1)]);
                else if (scene.views.size() > 1)
                    scene.views.pop_back();
                break;
            default:
                editView(scene.views[in.ConsumeIntegralInRange<size_t>(0, scene.views.size() - 1)], in);
                break;
        }
    }
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    static_assert(std::is_trivially_copyable_v<T>);
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
template <class T>
bool sameBytes(const std::optional<std::vector<T>>& a, const std::optional<std::vector<T>>& b) {
    return a.has_value() == b.has_value() && (!a || sameBytes(*a, *b));
}

// Draco quantises each coordinate to `bits` over the positions' bounding box.
bool closeVertices(const WarpMeshes& a, const WarpMeshes& b, int bits) {
    if (a.vertices.size() != b.vertices.size()) return false;
    float lo = 0, hi = 0;
    for (const auto& v : a.vertices)
        for (float c : v) lo = std::min(lo, c), hi = std::max(hi, c);
    const double step = (double(hi) - lo) / double((1u << bits) - 1);
    for (size_t i = 0; i < a.vertices.size(); ++i)
        for (int k = 0; k < 2; ++k)
            if (!(std::abs(double(a.vertices[i][k]) - b.vertices[i][k]) <= step + 1e-6 * (1 + std::abs(double(a.vertices[i][k])))))
                return false;
    return true;
}

[[noreturn]] void mismatch(uint32_t view, const char* what) {
    std::fprintf(stderr, "round trip: view %u: %s read back differs from what was written\n", view, what);
    std::abort();
}

void compare(const Scene& written, const Scene& read) {
    if (written.views.size() != read.views.size()) mismatch(0, "the view count");
    if (written.metadata != read.metadata) mismatch(0, "the metadata");
    if (written.statistics.has_value() != read.statistics.has_value() ||
        (written.statistics && !sameBytes(*written.statistics, *read.statistics)))
        mismatch(0, "the label statistics");
    for (uint32_t v = 0; v < written.views.size(); ++v) {
        const ViewContent& a = written.views[v];
        const ViewContent& b = read.views[v];
        const CameraRecord& ca = a.camera;
        const CameraRecord& cb = b.camera;
        if (ca.name != cb.name || ca.width != cb.width || ca.height != cb.height ||
            std::memcmp(&ca.fx, &cb.fx, 8) || std::memcmp(ca.rotation.data(), cb.rotation.data(), 32))
            mismatch(v, "the camera");
        if (a.image != b.image) mismatch(v, "the colour image");
        if (a.labelMap != b.labelMap) mismatch(v, "the label map");
        if (!sameBytes(a.superpixels, b.superpixels)) mismatch(v, "the superpixels");
        if (!sameBytes(a.labels, b.labels)) mismatch(v, "the labels");
        if (!sameBytes(a.depthSamples, b.depthSamples)) mismatch(v, "the depth samples");
        if (!sameBytes(a.likelihoodTerms, b.likelihoodTerms)) mismatch(v, "the likelihood terms");
        if (a.warpMeshes.has_value() != b.warpMeshes.has_value()) mismatch(v, "the warp meshes");
        if (a.warpMeshes) {
            if (a.warpMeshes->ranges != b.warpMeshes->ranges) mismatch(v, "the warp mesh ranges");
            const auto& ta = a.warpMeshes->triangles;
            const auto& tb = b.warpMeshes->triangles;
            for (size_t t = 0; t < std::min(ta.size(), tb.size()); ++t)
                if (ta[t] != tb[t]) {
                    std::fprintf(stderr, "triangle %zu: wrote %u %u %u, read %u %u %u\n", t, ta[t][0],
                                 ta[t][1], ta[t][2], tb[t][0], tb[t][1], tb[t][2]);
                    break;
                }
            if (ta != tb) {
                std::fprintf(stderr, "%zu triangles written, %zu read\n", ta.size(), tb.size());
                mismatch(v, "the warp mesh triangles");
            }
            if (!closeVertices(*a.warpMeshes, *b.warpMeshes, WriterOptions{}.dracoPositionBits))
                mismatch(v, "the warp mesh vertices");
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzedDataProvider in(data, size);
    Scene scene = baseScene();
    editScene(scene, in);

    // Level 1: the round trip is what is checked, not the compression ratio.
    PackageWriter writer(WriterOptions{.zstdLevel = 1});
    writer.setMetadata(scene.metadata);
    for (const ViewContent& view : scene.views) writer.addView(view);
    if (scene.statistics) writer.setLabelStatistics(*scene.statistics);
    auto bytes = writer.serialize();
    if (!bytes) return 0;
    auto reader = PackageReader::fromBytes(std::move(bytes).value(), "fuzz.tpk");
    if (!reader) return 0;
    const auto read = decode(*reader, false);
    if (read) compare(scene, *read);
    return 0;
}

#include "ViewWork.h"

#include <chrono>

#include "stages/Selection.h"

namespace tessera::baker {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class T>
uint64_t vectorBytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

uint64_t matBytes(const cv::Mat& m) {
    return m.total() * m.elemSize();
}

uint64_t geometryBytes(const ViewGeometry& g) {
    uint64_t bytes = vectorBytes(g.samples) + vectorBytes(g.superpixels);
    for (const auto& s : g.samples) bytes += vectorBytes(s.samples) + vectorBytes(s.world);
    for (const auto& s : g.superpixels) {
        bytes += vectorBytes(s.mesh.vertices) + vectorBytes(s.mesh.triangles) + vectorBytes(s.mesh.cellTriangle);
        if (s.warp) {
            // The dense LDLT of the 2V x 2V normal matrix dominates; then per sample its
            // location, weight and source, per vertex its source and the triangles.
            const uint64_t n = 2 * s.warp->vertexCount();
            bytes += n * n * sizeof(double) + 3 * n * sizeof(double);
            bytes += s.warp->sampleCount() * (sizeof(ibr::MeshLocation) + sizeof(double) + sizeof(Eigen::Vector2d));
            bytes += s.warp->vertexCount() * sizeof(Eigen::Vector2d) + vectorBytes(s.mesh.triangles);
        }
    }
    return bytes;
}

}  // namespace

ViewStageTimes& ViewStageTimes::operator+=(const ViewStageTimes& o) {
    image += o.image;
    superpixels += o.superpixels;
    samples += o.samples;
    synthesis += o.synthesis;
    geometry += o.geometry;
    return *this;
}

Result<ViewState> computeViewState(const InputView& view, const ViewWorkOptions& options,
                                   ViewStageTimes& times) {
    ViewState state;
    auto t0 = std::chrono::steady_clock::now();
    if (!view.image.empty()) {
        state.image = view.image;
    } else {
        TESSERA_TRY(state.image, loadImage(view));
    }
    times.image += secondsSince(t0);

    t0 = std::chrono::steady_clock::now();
    TESSERA_TRY(state.superpixels, computeSuperpixels(state.image, options.superpixels));
    times.superpixels += secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    TESSERA_TRY(const auto observations, loadObservations(view));
    state.pointIds = sortedPointIds(observations);
    TESSERA_TRY(auto samples, computeDepthSamples(state.superpixels, view.camera, observations,
                                                  options.depthSamples));
    times.samples += secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    TESSERA_TRY(auto synthetic, synthesiseDepth(state.superpixels, samples, options.synthesis));
    times.synthesis += secondsSince(t0);
    state.synthesis = synthetic.counts;
    t0 = std::chrono::steady_clock::now();
    TESSERA_TRY(state.geometry,
                buildGeometry(view.camera, state.superpixels, samples, synthetic, options.geometry));
    const SelectionInput self{&view, &state.image, &state.superpixels, &state.geometry, &state.pointIds};
    state.depthMap = surfaceDepthMap(self);
    times.geometry += secondsSince(t0);
    state.bytes = approxBytes(state);
    return state;
}

void keepTargetData(ViewState& state) {
    state.geometry.samples = {};
    for (auto& g : state.geometry.superpixels) {
        g.mesh = {};
        g.warp.reset();
    }
    state.superpixels.neighbours = {};
    state.bytes = approxBytes(state);
}

uint64_t approxBytes(const ViewState& state) {
    uint64_t bytes = matBytes(state.image) + matBytes(state.superpixels.labels) + matBytes(state.depthMap);
    bytes += vectorBytes(state.superpixels.superpixels) + vectorBytes(state.superpixels.neighbours);
    bytes += vectorBytes(state.pointIds);
    for (const auto& n : state.superpixels.neighbours) bytes += vectorBytes(n);
    return bytes + geometryBytes(state.geometry);
}

}  // namespace tessera::baker

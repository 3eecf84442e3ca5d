#include "tessera/frame/FrameUniforms.h"

#include <algorithm>

#include "tessera/frame/SeamFill.h"
#include "tessera/ibr/BlendWeights.h"

namespace tessera::frame {
namespace {

gpu::vec4 row(const Eigen::Matrix<double, 3, 4>& m, int r) {
    return {float(m(r, 0)), float(m(r, 1)), float(m(r, 2)), float(m(r, 3))};
}
gpu::vec4 vec(const Eigen::Vector3d& v) {
    return {float(v.x()), float(v.y()), float(v.z()), 0.0f};
}

// Relative: fragments within half the surface's depth behind it blend, two layers within it
// agree on the surface, and a view sees past a fragment by more than it. The approximate
// per-superpixel geometry needs the slack; a tighter tolerance loses on every capture, a
// much looser one costs the captures around buildings (docs/quality-decomposition.md).
constexpr float kDepthTolerance = 0.5f;
constexpr float kResolutionWeight = 0.1f;  // ibr::blendPenalty's resolutionWeight
static_assert(gpu::kRefutingViews == ibr::kRefutingViews, "the blend's visibility test mirrors ibr");

// RenderSettings::confidenceFill, where it applies.
bool confidenceFill(const RenderSettings& s) { return s.confidenceWeights && s.confidenceFill; }

}  // namespace

gpu::FrameUniforms frameUniforms(const ibr::Camera& camera, uint32_t width, uint32_t height,
                                 double spacing, const RenderSettings& settings,
                                 std::span<const ViewData* const> layers,
                                 std::span<const std::array<float, 3>> exposures) {
    gpu::FrameUniforms u{};
    const auto proj = camera.projectionMatrix();
    u.novelProj0 = row(proj, 0);
    u.novelProj1 = row(proj, 1);
    u.novelProj2 = row(proj, 2);
    const Eigen::Matrix3d ray = camera.rotation().transpose() * camera.Kinv();
    u.novelRay0 = vec(ray.row(0).transpose());
    u.novelRay1 = vec(ray.row(1).transpose());
    u.novelRay2 = vec(ray.row(2).transpose());
    u.novelCentre = vec(camera.centre());
    u.viewport = {float(width), float(height), float(1e-3 * spacing), float(layers.size())};
    u.blend = {kDepthTolerance, kResolutionWeight,
               float(std::clamp(settings.blendViews, 1, gpu::kMaxLayers)),
               settings.labelTint ? 1.0f : 0.0f};
    u.confidence = {settings.confidenceWeights ? 1.0f : 0.0f, confidenceFill(settings) ? 1.0f : 0.0f,
                    ibr::kOpacityFadePenalty, settings.agreementFill ? ibr::kAgreementMse : 0.0f};
    u.visibility = {settings.visibilityTest ? 1.0f : 0.0f, ibr::kRefutableConfidence,
                    settings.seamFill ? 1.0f : 0.0f, float(kSeamFillConfidence)};
    u.epipole = {ibr::kEpipolePenalty, 0.0f, 0.0f, 0.0f};
    u.sampling = {settings.bicubic ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f};
    u.lone = {settings.loneViewFill ? ibr::kLoneViewOpacity : 1.0f, 0.0f, 0.0f, 0.0f};
    for (size_t i = 0; i < layers.size() && i < size_t(gpu::kMaxLayers); ++i) {
        const ibr::Camera& c = layers[i]->camera;
        const auto pm = c.projectionMatrix();
        u.layers[i] = {row(pm, 0), row(pm, 1), row(pm, 2), vec(c.centre()),
                       {float(c.width()), float(c.height()), 1.0f / float(c.width()),
                        1.0f / float(c.height())},
                       {1.0f, 1.0f, 1.0f, 1.0f}};
        if (settings.exposureAgreement && i < exposures.size()) {
            const auto& e = exposures[i];
            u.layers[i].exposure = {e[0], e[1], e[2], 1.0f};
        }
    }
    return u;
}

std::array<uint32_t, 4> planarSuperpixelsDrawn(std::span<const ViewData* const> layers, RenderMode mode) {
    std::array<uint32_t, 4> drawn{};
    for (const ViewData* view : layers) {
        const ModeBatches& b = view->modes[size_t(mode)];
        drawn[0] += b.fplanCount;
        drawn[1] += b.planCount;
        drawn[3] += b.meshSuperpixels;
    }
    return drawn;
}

}  // namespace tessera::frame

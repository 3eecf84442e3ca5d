#pragma once
// How a frame is drawn: the render mode (which method draws each superpixel) and the
// settings of the blend and the hole fill. Shared by the Vulkan renderer
// (tessera/renderer/Renderer.h re-exports these names) and the web player.

#include <array>
#include <cstdint>
#include <string>

#include "tessera/core/Result.h"

namespace tessera::frame {

// Which method draws each superpixel. Selective uses the baked labels; the others force one
// method for every superpixel (PLAN falls back to FPLAN where a superpixel has no plane,
// SWARP falls back to FPLAN where it has no mesh).
enum class RenderMode : uint8_t { Selective = 0, FPlan = 1, Plan = 2, SWarp = 3, Mesh = 4 };
constexpr std::array<RenderMode, 5> kAllModes{RenderMode::Selective, RenderMode::FPlan, RenderMode::Plan,
                                              RenderMode::SWarp, RenderMode::Mesh};
const char* modeName(RenderMode mode);  // "selective", "fplan", "plan", "swarp", "mesh"
Result<RenderMode> modeFromName(const std::string& name);

enum class WarpSolve : uint8_t { Auto, Device, Cpu };

struct RenderSettings {
    RenderMode mode = RenderMode::Selective;
    // Tint every pixel by the label of the superpixel it came from (FPLAN dark red, PLAN
    // medium red, SWARP blue, as in the paper's Figure 4).
    bool labelTint = false;
    bool fillHoles = true;
    // Per pixel, the views (of the frame's layers that pass the soft depth test) that blend:
    // the best blendViews by ULR penalty, weighted against the next one's (1..kMaxLayers).
    // Chaurasia et al. blend the two best; three, with the exposures divided out of the
    // agreement, gain more on the real captures than they cost (docs/quality-decomposition.md).
    int blendViews = 3;
    // Of the blended views, weigh each also by its superpixel's photo-consistency at bake
    // time (ibr::blendConfidence: how well its surface explained the other photos), so that a
    // misplaced superpixel yields to the views that agree with the photos. Packages before
    // 1.2 carry none: every fragment weighs 1, the blend is the ULR one. tessera-view
    // --no-confidence turns it off.
    bool confidenceWeights = true;
    // Also let the hole fill show through a pixel in proportion to how inconsistent its
    // fragments are: the pixel's opacity comes from the confidences of the views blended
    // there (ibr::blendOpacity: the best of them, faded in with the view's penalty), and the
    // pull-push fill takes the rest. A misplaced fragment that no consistent one backs is
    // faded into its surroundings instead of drawn as it is. Only with confidenceWeights. An
    // unfilled render (fillHoles false) is the filled one with its holes left: coverage stays
    // binary and covered pixels have the same colours. tessera-view --no-confidence-fill
    // turns it off.
    bool confidenceFill = true;
    // Also fade a pixel into the fill where the views blended there disagree on its colour
    // (ibr::blendAgreement): the fill's local average is the better guess than the mix of a
    // right and a wrong view. Any package; unfilled renders as above. tessera-view
    // --no-agreement-fill turns it off.
    bool agreementFill = true;
    // The agreement compares the views' colours with their exposure divided out
    // (ViewInfo::exposure): two photos of one surface taken at different exposures agree.
    // The blended colour is the same either way. tessera-view --no-exposure turns it off.
    bool exposureAgreement = true;
    // Also fade a pixel into the fill where only one of the frame's views draws its surface
    // (ibr::loneViewOpacity): nothing confirms that view's fragment there, and on the shared
    // captures the local average scores better than what such fragments draw.
    // Faded in with the view's penalty: at an input camera its photo stays. Any package;
    // unfilled renders as above. tessera-view --no-lone-view-fill turns it off.
    bool loneViewFill = true;
    // The blend's visibility test (ibr::blendVisibleSurfaceDepth): where the layers disagree
    // on a pixel's surface, a fragment that two of the frame's other views see past (all they
    // draw at its pixel in their own camera is farther) is empty space, however many layers
    // agree on it. Any package. tessera-view --no-visibility-test turns it off.
    bool visibilityTest = true;
    // The seam fill: each superpixel also draws a fringe, the pixels of its neighbours next to
    // its outline (up to 2 source pixels; tessera/frame/SeamFill.h), at its own surface, so
    // that the cracks that open between a view's neighbouring superpixels in the novel view
    // are drawn from that view. A fringe goes to a neighbour no nearer than the pixel's owner,
    // never fattening a foreground superpixel over its background, and weighs half in the
    // blend. tessera-view --no-seam-fill turns it off.
    bool seamFill = true;
    // How a layer samples its photo: the Catmull-Rom bicubic (shaders/LayerShade.glsl) or the
    // texture unit's bilinear. Bilinear interpolation between texels is a low-pass filter (at
    // half a texel it averages the two), so every layer came out softer than its photo; the
    // bicubic keeps more of the detail, and gives the photo back at its own camera as the
    // bilinear does (docs/quality-decomposition.md). 9 bilinear taps instead of one. tessera-view
    // --bilinear turns it off.
    bool bicubic = true;
    // Where the per-frame SWARP work (project the samples, solve, plausibility check) runs:
    // Device, one compute dispatch per layer; Cpu, on worker threads, the reference the
    // device path matches (tests/renderer WarpOnDevice); Auto, on the device when it is a
    // GPU and on the CPU when the Vulkan device is the CPU itself (lavapipe: there the shader
    // solve costs several times the threaded one, docs/results.md). tessera-view --cpu-warp,
    // --device-warp.
    WarpSolve warpSolve = WarpSolve::Auto;
};

// The most input views a frame draws (shaders/SharedTypes.h kMaxLayers).
inline constexpr int kMaxViewsPerFrame = 8;

}  // namespace tessera::frame

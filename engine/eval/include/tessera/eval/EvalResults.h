#pragma once
// What `tessera-view --eval` measures, and its JSON for scripts. Pure data: the app fills
// it from renders, tests fill it by hand. The JSON's top level has exactly the keys
//   "views":    [{"name", "psnr": {mode: dB}, "ssim": {mode: x}, "coverage": {mode: x},
//                 "holes": {mode: x}}]
//   "mean":     {"psnr": {mode: dB}, "ssim": {mode: x}}
//   "frame_ms": {mode: median ms}
//   "device":   the Vulkan device's name
//   "size":     [w, h]
// and "render_scale" (--render-scale) when the views were rendered below their size, with
// the modes in the order they were rendered. "holes" is the fraction of the view's
// pixels that needed hole filling (0 = all covered by the input views), "coverage" the
// fraction the input views covered, 1 - holes. Non-finite numbers (PSNR of identical
// images) are written as null.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tessera::eval {

struct EvalResults {
    struct View {
        std::string name;
        // One entry per mode, in `modes` order.
        std::vector<double> psnr, ssim, holes, frameMs;  // holes: filled fraction
    };
    std::vector<std::string> modes;
    std::vector<View> views;
    std::string device;
    int width = 0, height = 0;
    // The fraction of each photo's size the views were rendered at (upscaled to it to be
    // scored; --render-scale); the JSON has "render_scale" only when it is not 1.
    double renderScale = 1.0;

    // Means over views (per mode) and the median frame time over views (per mode).
    std::vector<double> meanPsnr() const;
    std::vector<double> meanSsim() const;
    std::vector<double> medianFrameMs() const;
    // The mode with the highest mean PSNR among those other than `exclude` (-1 when none).
    int bestMode(const std::string& exclude = "") const;
};

nlohmann::ordered_json evalJson(const EvalResults& results);

// The table printed at the end of --eval (and by scripts/demo): PSNR / SSIM / holes per
// view and mode, the means, the median frame time, and selective against the best other mode.
std::string evalTable(const EvalResults& results);

}  // namespace tessera::eval

#pragma once
// Full-reference image quality of a render against its ground-truth photo, on the RGB
// channels (alpha ignored). Both definitions match OpenCV's quality module (checked by
// tests/eval/OpenCvAgreementTest), so numbers compare with tools built on it:
// - PSNR: 10 log10(255^2 / MSE), the MSE taken over all R, G and B samples together (what
//   cv::quality::QualityPSNR gives for the image seen as one channel). +inf when equal.
// - SSIM (Wang et al. 2004): per channel, Gaussian window 11x11 with sigma 1.5, K1 0.01,
//   K2 0.03, L 255, the window reflected at the borders (OpenCV's BORDER_REFLECT_101), the
//   mean of the full-size SSIM map; then the mean of the R, G and B scores (what
//   cv::quality::QualitySSIM returns per channel, averaged).

#include "tessera/core/Result.h"
#include "tessera/eval/Image.h"

namespace tessera::eval {

// Both images must have the same size (an error otherwise).
Result<double> psnr(const Image& a, const Image& b);
Result<double> ssim(const Image& a, const Image& b);

// The heat map of the report's sheets: per pixel the mean absolute RGB difference, from
// black (0) through purple, red and yellow to white (kHeatMapMaxError and above). A fixed
// scale, so that sheets of different views and runs compare.
constexpr double kHeatMapMaxError = 64.0;
Result<Image> errorHeatMap(const Image& a, const Image& b);
Rgba heatColour(double t);  // t in [0, 1]

}  // namespace tessera::eval

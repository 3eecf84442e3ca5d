#pragma once
// Stage 2 of the bake: SLIC oversegmentation of one view, with what the later stages need
// per superpixel (bounding box, size, centroid, Lab colour and histogram) and the
// 4-neighbour adjacency graph (docs/baking.md).
//
// Pure function of its inputs; safe for untrusted images (bad type or size is an Error).

#include <tessera/core/Result.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace tessera::baker {

enum class SlicAlgorithm { Slic, Slico, Mslic };

struct SuperpixelOptions {
    SlicAlgorithm algorithm = SlicAlgorithm::Slic;
    // Nominal superpixel edge length in pixels: 24 gives ~2700 superpixels on a 1536x1024
    // image, within the "15-30 px on ~1 MP" range of the literature.
    int regionSize = 24;
    // Compactness (OpenCV "ruler"); larger is more regular. Ignored by SLICO (adaptive).
    // SLIC runs on OpenCV's 8-bit Lab, whose L spans 0..255 instead of 0..100, so colour
    // distances are ~2.5x those of real Lab: 25 here is about the m = 10 of Achanta et al.
    // (on herzjesu25, 10 gives ragged boundaries, 25 compact ones that still follow edges).
    float ruler = 25.0f;
    int iterations = 10;
    // Fragments smaller than this percentage of the nominal superpixel area are merged into
    // a neighbour (OpenCV enforceLabelConnectivity); 0 skips the merge.
    int minElementSizePercent = 25;
};

inline constexpr int kLabHistogramBins = 20;  // per channel
// Three concatenated 20-bin histograms (L, a, b), each normalised to sum 1/3 so the whole
// vector sums to 1.
using LabHistogram = std::array<float, 3 * kLabHistogramBins>;

// Chi-squared distance sum_k (a_k - b_k)^2 / (a_k + b_k), skipping empty bins; in [0, 2].
float chi2(const LabHistogram& a, const LabHistogram& b);

struct Superpixel {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box, x1/y1 exclusive
    int pixelCount = 0;
    Eigen::Vector2d centroid{0, 0};    // pixel-centre convention of ibr::Camera: (x + 0.5, y + 0.5)
    Eigen::Vector3f meanLab{0, 0, 0};  // CIE L* in [0, 100], a*, b* in about [-128, 127]
    LabHistogram histogram{};
};

struct SuperpixelResult {
    cv::Mat labels;  // CV_32S, ids 0..n-1, numbered by first appearance in raster order
    std::vector<Superpixel> superpixels;
    std::vector<std::vector<int>> neighbours;  // sorted, symmetric, no self loops
    double seconds = 0;

    int count() const { return static_cast<int>(superpixels.size()); }
};

// Oversegments a CV_8UC3 BGR image. Errors: empty image, wrong type, options out of range.
Result<SuperpixelResult> computeSuperpixels(const cv::Mat& bgr, const SuperpixelOptions& options);

}  // namespace tessera::baker

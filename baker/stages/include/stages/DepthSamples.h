#pragma once
// Stage 3 of the bake: the view's sparse 3D points become depth samples of the superpixels
// under their projections (docs/baking.md).
//
// Pure function of its inputs; safe for untrusted data (non-finite points are dropped,
// a label map that does not match the camera is an Error).

#include "import/PointObservation.h"
#include "stages/Superpixels.h"

#include <tessera/core/Result.h>
#include <tessera/ibr/Camera.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace tessera::baker {

inline constexpr std::uint64_t kSyntheticPointId = std::numeric_limits<std::uint64_t>::max();

struct DepthSample {
    Eigen::Vector2d pixel{0, 0};  // where the sample lies in the view (projection of the point)
    double depth = 0;             // camera z
    std::uint64_t pointId = kSyntheticPointId;
    bool synthetic = false;
};

struct DepthSampleOptions {
    // A point whose projection lands farther than this (px) from its observation is
    // inconsistent with the camera (bad triangulation or a wrong match) and is dropped.
    double maxReprojectionErrorPx = 2.0;
    // Points closer than this camera z are treated as behind the camera.
    double minDepth = 1e-9;
    // A point seen by fewer views than this is a weak sample (0: none is): by default a
    // dense point only two views agreed on. Two views that got a depth wrong the same way
    // (repeated texture, a reflection, a depth edge) make the torn fragments of herzjesu25's
    // right wall. Weak samples are dropped where a superpixel also has well-seen ones (SfM
    // points, dense points three or more views agreed on), and by default also where they
    // are all it has: the superpixel is then a target of depth synthesis. Only in views
    // where that is the exception: minWellSeenShare. The captures of
    // docs/quality-decomposition.md compare the settings.
    std::uint32_t minViews = 3;
    // A superpixel whose samples are all weak keeps them where it has at least this many
    // (default: never; 1: always).
    int minWeakSamples = std::numeric_limits<int>::max();
    // Weak samples are dropped only in a view whose dense samples are mostly well seen (at
    // least this share of them): there a two-view depth is the exception, and suspect. Where
    // few points are seen by three views (a wide baseline, a view at the end of a capture),
    // two-view depth is much of the geometry, and is kept. Dropping them in every view (0)
    // helps some captures and hurts others; 0.75 hurts none of docs/quality-decomposition.md.
    double minWellSeenShare = 0.75;
};

struct DepthSampleResult {
    // Per superpixel: its real samples, in the order of the observations.
    std::vector<std::vector<DepthSample>> samples;
    // Per superpixel: median sample depth (mean of the two middle ones for an even count),
    // NaN without samples.
    std::vector<double> medianDepth;
    int kept = 0;
    int droppedBehind = 0;        // behind the camera, or non-finite
    int droppedOutside = 0;       // projection outside the image
    int droppedReprojection = 0;  // projection too far from the observation
    int droppedWeak = 0;          // weak samples left out (see minViews)
    // Of the dense samples (those with a view count), the share that is well seen; NaN
    // without any.
    double wellSeenShare = std::numeric_limits<double>::quiet_NaN();
    double seconds = 0;

    int count(int superpixel) const { return static_cast<int>(samples[superpixel].size()); }
};

// Errors: the label map is not CV_32S of the camera's size, or has ids outside the
// superpixel list; options out of range.
Result<DepthSampleResult> computeDepthSamples(const SuperpixelResult& superpixels,
                                              const ibr::Camera& camera,
                                              const std::vector<PointObservation>& observations,
                                              const DepthSampleOptions& options = {});

// Median of the depths of a sample list; NaN when empty.
double medianDepth(const std::vector<DepthSample>& samples);

}  // namespace tessera::baker

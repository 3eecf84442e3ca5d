#pragma once
// Positions for synthetic depth samples: a jittered grid clipped to a superpixel's mask.
// Internal to the depth synthesis stage.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

namespace tessera::baker {

struct Superpixel;

// At least min(wanted, pixelCount) distinct pixel centres of superpixel id, one per occupied
// cell of a grid over its bounding box; each is the mask pixel of its cell nearest to a
// jittered point of the cell. The jitter is a hash of (id, cell), so the positions are
// deterministic. Cells shrink until enough of them hold mask pixels.
std::vector<Eigen::Vector2d> jitteredGridPositions(const cv::Mat& labels, const Superpixel& sp,
                                                   int id, int wanted);

}  // namespace tessera::baker

#pragma once
// One view prepared for stereo and its depth map: the grey image at the working resolution,
// the pinhole camera matching it, the neighbours it is matched against, and the per-pixel
// depth (camera z, 0 = none) and photo-consistency (ZNCC) the plane sweep found.

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/ibr/Camera.h"

namespace tessera::densify {

struct StereoView {
    std::string name;
    uint32_t visIndex = 0;       // index in the model's images sorted by id (the .vis order)
    cv::Mat grey;                // CV_32FC1 in [0, 1], working resolution
    cv::Mat colour;              // CV_8UC3 BGR, working resolution (point colours)
    ibr::Camera camera;          // pinhole, matching `grey`
    double scaleToOriginal = 1;  // original pixels per working pixel
    double minDepth = 0;         // depth range from the view's sparse points
    double maxDepth = 0;
    std::vector<size_t> neighbours;  // indices into the view list, best first
};

struct DepthMap {
    cv::Mat depth;  // CV_32FC1, 0 where unknown
    cv::Mat score;  // CV_32FC1, aggregated ZNCC of the chosen depth
};

}  // namespace tessera::densify

#pragma once
// Fusion of the filtered depth maps into points with visibility: each kept pixel (on a grid
// of `step` pixels) and the neighbour pixels that agree with it become one point, the mean
// of their back-projections, visible in all of those views. Pixels merged into a point are
// not emitted again by their own view.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "densify/ConsistencyFilter.h"

namespace tessera::densify {

struct FusedPoint {
    Eigen::Vector3f position;
    std::array<uint8_t, 3> rgb{0, 0, 0};
    std::vector<uint32_t> visibleIn;  // .vis indices (StereoView::visIndex), sorted
};

struct FusionOptions {
    int step = 2;  // emit at most one point per step x step working pixels of a view
};

// Where fused points go, in the order they are fused: kept in memory (FusionResult) or
// streamed to the output (Densify.cpp), so that a capture's points need not fit in memory.
class FusionSink {
public:
    virtual ~FusionSink() = default;
    // reprojectionErrors: distances (original-image pixels) between the point's projection
    // and the pixel it was measured at, one per view it projects into.
    virtual void add(FusedPoint&& point, std::span<const float> reprojectionErrors) = 0;
};

struct FusionResult final : FusionSink {
    std::vector<FusedPoint> points;
    std::vector<float> reprojectionErrors;  // all points', in order

    void add(FusedPoint&& point, std::span<const float> errors) override {
        points.push_back(std::move(point));
        reprojectionErrors.insert(reprojectionErrors.end(), errors.begin(), errors.end());
    }
};

// Fuses view v's map (one step of fuseDepthMaps, which fuses the views in index order), for
// a caller that streams over the views: maps[v] and its neighbours' maps must be there
// (the others may be empty), used[v] and the used mask of every neighbour not fused yet
// allocated (zeros, CV_8UC1 of the map's size, when first allocated). The used mask of a
// view fused already is empty or not: nothing reads it again, an empty one is not written.
void fuseView(const std::vector<StereoView>& views, const std::vector<DepthMap>& maps, std::vector<cv::Mat>& used,
              size_t v, const ConsistencyOptions& consistency, const FusionOptions& options, FusionSink& sink);

FusionResult fuseDepthMaps(const std::vector<StereoView>& views, const std::vector<DepthMap>& maps,
                           const ConsistencyOptions& consistency, const FusionOptions& options);

}  // namespace tessera::densify

#pragma once
// One view's share of the bake, computed when a view first needs it and dropped when no
// pending view does: its image, superpixels, depth samples, depth synthesis and geometry
// (FPLAN, PLAN, SWARP), and the surface depth map the selection reads of it as a target.
// Depends on nothing but the view itself (its camera, photo and observations), so any view
// can be computed (or computed again) at any time with the same result.

#include <opencv2/core.hpp>

#include <cstdint>

#include "import/CaptureImport.h"
#include "stages/DepthSamples.h"
#include "stages/DepthSynthesis.h"
#include "stages/Geometry.h"
#include "stages/Superpixels.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

struct ViewWorkOptions {
    SuperpixelOptions superpixels;
    DepthSampleOptions depthSamples;
    DepthSynthesisOptions synthesis;
    GeometryOptions geometry;
};

// Seconds per stage of one view (summed over views for the stage report).
struct ViewStageTimes {
    double image = 0, superpixels = 0, samples = 0, synthesis = 0, geometry = 0;
    ViewStageTimes& operator+=(const ViewStageTimes& o);
};

struct ViewState {
    cv::Mat image;  // CV_8UC3 BGR, as baked
    SuperpixelResult superpixels;
    ViewGeometry geometry;
    cv::Mat depthMap;   // surfaceDepthMap(): read when the view is a selection target
    std::vector<uint64_t> pointIds;  // the points it observes, sorted (SelectionInput::pointIds)
    SynthesisCounts synthesis;       // what depth synthesis did with its superpixels (the report)
    uint64_t bytes = 0; // approximate memory held (approxBytes)
};

// The view's image (loaded unless `view.image` is already) and observations (read from the
// observation file, dropped after the depth samples but for their point ids), then superpixels -> depth
// samples -> synthesis -> geometry -> its depth map. The depth samples and synthesis results
// are dropped once the geometry holds what later stages read of them.
Result<ViewState> computeViewState(const InputView& view, const ViewWorkOptions& options,
                                   ViewStageTimes& times);

// Keeps only what the selection reads of a view as a target of other views (its image,
// label map, depth map, point ids and per-superpixel depth and plane): once the view itself is decided
// and packed, its depth samples, warp meshes and warp systems are not read again. A small
// fraction of the state (the warp systems' factorisations dominate it).
void keepTargetData(ViewState& state);

// The heap memory a state holds, approximately (buffers and vectors, the warp systems'
// dense factorisations).
uint64_t approxBytes(const ViewState& state);

}  // namespace tessera::baker

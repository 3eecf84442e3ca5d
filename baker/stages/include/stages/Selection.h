#pragma once
// Stage 6 of the bake: the MAP choice of a rendering method per superpixel (paper Eq. 10-13).
// Every superpixel of view j is re-rendered into each other view i it is visible in, with
// each method: its pixels are mapped into i (a plane homography for FPLAN and PLAN, the
// solved warp for SWARP) and compared with i's colours (photometric term), and its real
// points are mapped the same way and compared with where they truly project (geometric
// term). Occlusion-aware: a view counts only where the superpixel is visible in it.

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "import/CaptureImport.h"
#include "import/NearestViews.h"
#include "import/PointObservation.h"
#include "stages/Geometry.h"
#include "stages/Labels.h"
#include "stages/Likelihood.h"
#include "stages/Superpixels.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

struct SelectionOptions {
    LikelihoodOptions likelihood;
    // Evaluate against the K nearest views (by camera centre); 0: all views when there are
    // at most 30, else the 30 nearest.
    int neighbours = 0;
    // Squared colour error charged for a pixel a method maps outside the target image.
    double outsidePenalty = 0.1;
    // A point of a superpixel counts as visible in a view when its depth there is at most
    // this factor times the depth of what the view sees at that place (its superpixel's
    // surface); hidden pixels are left out of the photometric term.
    double occlusionTolerance = 1.15;
    // A view is evaluated only when at least this fraction of the superpixel is visible in it.
    double minVisibleFraction = 0.5;
};

// The per-target-view numbers behind one decision (for the editor's inspector).
struct TargetTerms {
    uint32_t superpixel = 0;
    uint32_t targetView = 0;
    std::array<float, kLabelCount> logGeom{};
    std::array<float, kLabelCount> logPhoto{};
};

struct SuperpixelDecision {
    Label label = Label::FPlan;
    std::array<double, kLabelCount> logGeom{};
    std::array<double, kLabelCount> logPhoto{};
    std::array<double, kLabelCount> logPosterior{};
    // Per label: the RMS colour error of its mapping into the targets, over the pixels that
    // land visible inside them (median of the targets' ViewEvidence::visibleMse, square
    // root); -1 where no target saw it. The package's SuperpixelRecord::photoError.
    std::array<double, kLabelCount> photoError{-1, -1, -1, -1};
    int targets = 0;  // views evaluated
};

struct ViewSelection {
    std::vector<SuperpixelDecision> decisions;
    std::vector<TargetTerms> terms;  // sorted by superpixel, then target view
};

// What selection needs of each baked view.
struct SelectionInput {
    const InputView* view = nullptr;
    const cv::Mat* image = nullptr;  // the view's baked image (null: view->image)
    const SuperpixelResult* superpixels = nullptr;
    const ViewGeometry* geometry = nullptr;
    // The ids of the points the view observes, sorted and unique (sortedPointIds): a
    // superpixel with real points is scored against the neighbours that see one of them.
    const std::vector<uint64_t>* pointIds = nullptr;
};

// Each view's approximate depth map (its superpixels' surfaces): what a view sees in front
// of a superpixel re-rendered into it is an occluder. The selection reads it of the target
// views.
cv::Mat surfaceDepthMap(const SelectionInput& view);

// The selection one view at a time, for a bake that keeps only some views in memory: built
// once from every view's camera (each view's neighbours), it decides a view from its own
// data and its neighbours' (which of them see its points: their pointIds).
class LabelSelector {
public:
    // Reads only each view's InputView (camera).
    static Result<LabelSelector> create(std::span<const SelectionInput> views, const SelectionOptions& options);

    const std::vector<int>& neighboursOf(size_t view) const { return m_neighbours[view]; }
    const std::vector<std::vector<int>>& neighbours() const { return m_neighbours; }

    // Decides view j. views[i] must hold superpixels, geometry and pointIds, and depthMaps[i]
    // its surfaceDepthMap, for i = j and every neighbour of j (the rest may be null).
    // Deterministic whatever the thread count (parallel over superpixels).
    ViewSelection select(size_t j, std::span<const SelectionInput> views,
                         std::span<const cv::Mat* const> depthMaps) const;

private:
    SelectionOptions m_options;
    std::vector<std::vector<int>> m_neighbours;
};

// Decides the labels of the views listed in `which` (every view when empty). A listed view
// needs its superpixels and geometry, and so does each of its nearestViews(); the others
// need only their InputView (camera and observations). Returns one ViewSelection per view,
// empty for those not listed. Deterministic whatever the thread count, and a view's result
// does not depend on which other views are listed.
Result<std::vector<ViewSelection>> selectLabels(std::span<const SelectionInput> views,
                                                const SelectionOptions& options,
                                                std::span<const size_t> which = {});

}  // namespace tessera::baker

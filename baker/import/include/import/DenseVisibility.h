#pragma once
// Dense points in the views that see them but whose stereo did not list them.
//
// A dense point's .vis names the views whose depth maps agreed on it. Where a view's own
// stereo found no depth (a dark, weakly textured surface such as castle30's tractor body,
// seen from close by), or matched the wall behind it, that view lists none of the surface's
// points, although the stereo of other views reconstructed them: the bake then gives the
// view's superpixels there depth synthesised from elsewhere (or the wall's), and the surface
// is drawn torn apart or not at all. This adds a point to a baked view's observations where,
// in that view (each view cut into cells of `cellSize` pixels; "around" is a cell and its 8
// neighbours),
//   - it is the front surface: no dense point lies more than `depthTolerance` (relative)
//     nearer around it;
//   - it adds what the view's stereo lacks: no point the view lists lies around it at its
//     depth or nearer (within the tolerance), so it is either where the view has no depth or
//     in front of what the view saw. Repeating a surface the view already has only adds the
//     other views' noise to it;
//   - it is not alone: at least `minSupport` front points lie around it (a stray point
//     beyond a roof line or in the sky is not a surface);
//   - it has the photo's colour: the mean absolute difference of its PLY colour and the
//     view's photo, averaged over its cell, is at most `colourTolerance` (colour in [0, 1]).
//     A point of a wall behind the surface, seen through a gap in the front points, fails
//     this test, as does a wrong match of a repeated texture that lands on another colour.
// The added observations go to each view's record after its listed ones, in point order,
// with the point's listed view count: the same for every batch size and thread count, so
// that every shard of a bake adds the same (their merge stays byte-identical).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::baker {

struct Capture;
class ObservationStore;

struct DenseVisibilityOptions {
    bool enabled = true;
    int cellSize = 4;               // pixels of the view at its baked size
    double depthTolerance = 0.03;   // relative depth behind the nearest point still "front"
    double colourTolerance = 12.0 / 255.0;
    int minSupport = 4;             // front points in the 3x3 cells around the point
    // The cell grids (13 bytes a cell) of the views processed together; more views than fit
    // take more passes over the points.
    size_t memoryBudget = size_t{64} << 20;
};

struct DenseVisibilityReport {
    uint64_t added = 0;      // observations added
    uint64_t newPoints = 0;  // points that no baked view listed, now observed
};

// Appends the added observations of the dense cloud `ply` (with `<ply>.vis`) to the records
// of `capture.views` in `store`. Dense point p has id `firstId + p`; `observed[p]` says
// whether a baked view already observes it, and is set for the points observed now. The
// views' photos are decoded (their loaded images are used where present). Needs the PLY's
// colours: without them nothing is added. Errors name the file or the photo.
Result<DenseVisibilityReport> extendDenseVisibility(const std::filesystem::path& ply, const Capture& capture,
                                                    ObservationStore& store, uint64_t firstId,
                                                    std::vector<bool>& observed,
                                                    const DenseVisibilityOptions& options);

}  // namespace tessera::baker

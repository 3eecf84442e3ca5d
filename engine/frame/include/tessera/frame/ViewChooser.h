#pragma once
// Which input views a frame draws: of the nearest by ibr::selectViews (a spatial index over
// every view's pose), those that together cover the image (ibr/ViewCoverage.h: each view's
// footprint, from its SUPERPIXELS chunk, projected into the novel camera). What the Vulkan
// renderer and the web player choose with, so that both draw the same views.

#include <functional>
#include <optional>
#include <vector>

#include "tessera/format/PackageReader.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/ViewCoverage.h"
#include "tessera/ibr/ViewIndex.h"
#include "tessera/ibr/ViewSelection.h"

namespace tessera::frame {

class ViewChooser {
public:
    ViewChooser() = default;
    // `cameras`: every view's, in the package's order. `reader` must outlive the chooser; a
    // view's footprint is read from it the first time the view is a candidate (a view whose
    // SUPERPIXELS chunk does not decode, or is not loaded yet, covers nothing, and keeps
    // covering nothing). `coverageWeight`: RendererOptions::coverageWeight (0: the nearest
    // views only).
    ViewChooser(const format::PackageReader& reader, std::vector<ibr::Camera> cameras,
                double coverageWeight);

    size_t viewCount() const { return m_cameras.size(); }
    const ibr::ViewIndex& index() const { return m_index; }
    // The median distance between neighbouring views: selection's distance scale and the
    // frame's near plane (frameUniforms).
    double spacing() const { return m_spacing; }
    // ibr::defaultLayerCount: the views per frame for this capture (4 or 8).
    int defaultLayerCount() const;

    ibr::ViewSelectionOptions selectionOptions(int count) const;
    // The views selection ranks for `camera` among `candidates` (a scan: for the few
    // resident views).
    std::vector<int> rank(const ibr::Camera& camera, const std::vector<int>& candidates,
                          int count) const;
    // The same among every view where usable(view) (all when empty), by the spatial index:
    // its cost does not grow with the package's view count.
    std::vector<int> rankAll(const ibr::Camera& camera, int count,
                             const std::function<bool(int)>& usable = {}) const;

    // Of `candidates` (best first by viewScore), the `count` the frame draws: the nearest
    // weighed against what each adds to the image's coverage.
    std::vector<int> pickCovering(const ibr::Camera& camera, const std::vector<int>& candidates,
                                  int count) const;
    // ibr::viewFootprint of `view`, read from the package once and kept (small and fixed per
    // view, so that a long walk keeps every view's).
    const ibr::ViewFootprint& footprint(int view) const;
    // `view`'s ibr::coveredCells for `camera`, computed once per camera.
    const std::vector<char>& coverageCells(const ibr::Camera& camera, int view) const;

private:
    const format::PackageReader* m_reader = nullptr;
    std::vector<ibr::Camera> m_cameras;
    double m_coverageWeight = 1.0;
    ibr::ViewIndex m_index;  // every view's pose, for selection
    double m_spacing = 1;
    mutable std::vector<std::optional<ibr::ViewFootprint>> m_footprints;
    // Each view's coverage cells for m_coverageCamera, valid where m_cellsStamp equals
    // m_coverageStamp: a frame chooses views several times (prefetch, upload, draw) for
    // one camera, and projects each view's points once.
    mutable ibr::Camera m_coverageCamera;
    mutable uint64_t m_coverageStamp = 0;
    mutable std::vector<uint64_t> m_cellsStamp;
    mutable std::vector<std::vector<char>> m_coverageCells;
};

}  // namespace tessera::frame

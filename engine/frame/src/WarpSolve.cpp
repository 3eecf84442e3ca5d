#include "tessera/frame/WarpSolve.h"

#include "Parallel.h"

#include "tessera/ibr/WarpPlausibility.h"

namespace tessera::frame {
namespace {

// Triangles of one superpixel, or nothing when it cannot be placed in the novel view.
std::vector<WarpVertex> warpOne(const SuperpixelWarp& w, const ibr::Camera& source,
                                const ibr::Camera& novel) {
    const auto depth = ibr::medianDepth(novel, w.worldPoints);
    if (!depth) return {};
    std::vector<Eigen::Vector2d> targets;
    targets.reserve(w.worldPoints.size());
    for (const auto& x : w.worldPoints) {
        const Eigen::Vector3d c = novel.toCamera(x);
        // Points behind the camera have no projection: a warp through them would be wild.
        if (!(c.z() > 1e-6)) return {};
        const auto& k = novel.intrinsics();
        targets.emplace_back(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
    }
    auto solved = w.system.solve(targets);
    if (!solved) return {};
    // A warp that tears the mesh apart (conflicting sample depths) is drawn as the
    // fronto-parallel mesh instead (ibr/WarpPlausibility.h).
    const std::vector<Eigen::Vector2d> mesh = ibr::plausibleWarp(
        w.triangles, w.sourceVertices, source, w.sourceDepth, novel, std::move(*solved));
    std::vector<WarpVertex> out;
    out.reserve(w.triangles.size() * 3);
    for (const auto& tri : w.triangles)
        for (uint32_t v : tri) {
            const Eigen::Vector2d& p = mesh[v];
            const Eigen::Vector2d& s = w.sourceVertices[v];
            if (!p.allFinite()) return {};
            out.push_back(WarpVertex{{float(p.x()), float(p.y())},
                                     {float(s.x()), float(s.y())},
                                     float(*depth),
                                     w.word});
        }
    return out;
}

}  // namespace

uint32_t solveWarps(const ViewData& view, const std::vector<uint32_t>& warps,
                    const ibr::Camera& novel, std::vector<WarpVertex>& out) {
    std::vector<std::vector<WarpVertex>> results(warps.size());
    parallelFor(size_t(0), warps.size(), [&](size_t i) {
        results[i] = warpOne(view.warps[warps[i]], view.camera, novel);
    });
    uint32_t drawn = 0;
    for (const auto& r : results) {
        if (r.empty()) continue;
        out.insert(out.end(), r.begin(), r.end());
        ++drawn;
    }
    return drawn;
}

}  // namespace tessera::frame

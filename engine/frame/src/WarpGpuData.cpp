// The device solve's records of a view's warp systems, built on the loader's threads.
#include "tessera/frame/ViewData.h"

#include "tessera/ibr/Warp.h"

namespace tessera::frame {
namespace {

gpu::vec4 point(const Eigen::Vector3d& v) {
    return {float(v.x()), float(v.y()), float(v.z()), 0.0f};
}

}  // namespace

WarpGpuData buildWarpGpuData(const ViewData& view) {
    WarpGpuData g;
    const Eigen::Vector3d centre = view.camera.centre();
    for (const SuperpixelWarp& w : view.warps) {
        const size_t nk = w.worldPoints.size(), nv = w.sourceVertices.size();
        gpu::WarpHeader h{};
        h.samples = {uint32_t(g.samples.size()), uint32_t(nk), uint32_t(g.vertices.size()),
                     uint32_t(nv)};
        h.triangles = {uint32_t(g.triangles.size()), uint32_t(w.triangles.size()),
                       uint32_t(g.operatorWeights.size()), w.word};
        g.headers.push_back(h);
        for (size_t k = 0; k < nk; ++k) {
            // The sample as the source mesh sees it: the solve maps p - s, and V' = V at p = s.
            const ibr::MeshLocation& loc = w.system.sampleLocation(k);
            const auto& t = w.triangles[loc.triangle];
            const Eigen::Vector2d s = loc.barycentric(0) * w.sourceVertices[t[0]] +
                                      loc.barycentric(1) * w.sourceVertices[t[1]] +
                                      loc.barycentric(2) * w.sourceVertices[t[2]];
            g.samples.push_back(
                {point(w.worldPoints[k] - centre), {float(s.x()), float(s.y()), 0.0f, 0.0f}});
        }
        for (const Eigen::Vector2d& v : w.sourceVertices)
            g.vertices.push_back({{float(v.x()), float(v.y()), 0.0f, 0.0f},
                                  point(view.camera.unproject(v, w.sourceDepth) - centre)});
        for (const auto& t : w.triangles) g.triangles.push_back({t[0], t[1], t[2], 0});
        // Each 2x2 block of the operator (vertex v, sample k) is a scaled rotation
        // [[a, -b], [b, a]]: the energy does not change when the targets and the mesh turn
        // together (the data and prior terms are isotropic, the similarity term commutes with
        // R90), so (a, b) per block is all of it, half of the operator. Row-major by vertex.
        const Eigen::MatrixXd m = w.system.denseOperator();
        for (size_t v = 0; v < nv; ++v)
            for (size_t k = 0; k < nk; ++k) {
                const auto r = Eigen::Index(2 * v), c = Eigen::Index(2 * k);
                g.operatorWeights.push_back(float(0.5 * (m(r, c) + m(r + 1, c + 1))));
                g.operatorWeights.push_back(float(0.5 * (m(r + 1, c) - m(r, c + 1))));
            }
        g.outputVertices += 3 * uint32_t(w.triangles.size());
    }
    return g;
}

}  // namespace tessera::frame

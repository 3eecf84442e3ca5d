#include "tessera/frame/ViewDepthImage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "tessera/frame/ViewData.h"

namespace tessera::frame {
namespace {

// A plane seen from its camera has an inverse depth affine in the pixel: 1/z = a u + b v + c.
// From three of the quad's corners; the mean inverse depth of all four where they do not
// span a plane (a degenerate or edge-on quad).
Eigen::Vector3d inverseDepthPlane(const ibr::Camera& camera, const Eigen::Matrix3d& K,
                                  const std::array<std::array<float, 3>, 4>& quad) {
    Eigen::Matrix3d a;
    Eigen::Vector3d b;
    double mean = 0;
    int valid = 0;
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d c = camera.toCamera({quad[k][0], quad[k][1], quad[k][2]});
        if (!(c.z() > 0)) continue;
        mean += 1.0 / c.z();
        ++valid;
        if (k < 3) {
            const Eigen::Vector3d p = K * c / c.z();
            a.row(k) << p.x(), p.y(), 1.0;
            b(k) = 1.0 / c.z();
        }
    }
    if (valid == 0) return {0, 0, 0};
    mean /= valid;
    if (valid == 4) {
        Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
        if (lu.isInvertible()) {
            const Eigen::Vector3d x = lu.solve(b);
            if (x.allFinite()) return x;
        }
    }
    return {0, 0, mean};
}

}  // namespace

ViewDepthImage viewDepthImage(const ibr::Camera& camera, uint32_t width, uint32_t height,
                              const std::vector<uint32_t>& labelIds,
                              const std::vector<SuperpixelDraw>& draws) {
    ViewDepthImage image;
    image.width = std::max(1u, (width + kViewDepthBlock - 1) / kViewDepthBlock);
    image.height = std::max(1u, (height + kViewDepthBlock - 1) / kViewDepthBlock);
    constexpr float kInf = std::numeric_limits<float>::infinity();
    image.nearest.assign(size_t(image.width) * image.height, kInf);
    std::vector<Eigen::Vector3d> planes(draws.size(), Eigen::Vector3d::Zero());
    const Eigen::Matrix3d K = camera.K();
    for (size_t i = 0; i < draws.size(); ++i)
        if (draws[i].hasDepth)
            planes[i] = inverseDepthPlane(camera, K, draws[i].hasPlane ? draws[i].planQuad
                                                                       : draws[i].fplanQuad);
    if (labelIds.size() == size_t(width) * height) {
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x) {
                const uint32_t id = labelIds[size_t(y) * width + x];
                if (id >= planes.size()) continue;
                const Eigen::Vector3d& pl = planes[id];
                const double inv = pl.x() * (x + 0.5) + pl.y() * (y + 0.5) + pl.z();
                if (!(inv > 0)) continue;
                const float z = float(1.0 / inv);
                float& n = image.nearest[size_t(y / kViewDepthBlock) * image.width + x / kViewDepthBlock];
                n = std::min(n, z);
            }
    }
    for (float& n : image.nearest)
        if (n == kInf) n = -1.0f;
    return image;
}

}  // namespace tessera::frame

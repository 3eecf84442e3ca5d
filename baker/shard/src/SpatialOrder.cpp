#include "shard/SpatialOrder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tessera::baker {
namespace {

constexpr int kBitsPerAxis = 21;  // 3 x 21 bits: one 63-bit code

// The bits of v spread to every third position.
uint64_t spread(uint64_t v) {
    uint64_t out = 0;
    for (int b = 0; b < kBitsPerAxis; ++b) out |= ((v >> b) & 1u) << (3 * b);
    return out;
}

}  // namespace

std::vector<size_t> spatialOrder(std::span<const Eigen::Vector3d> centres) {
    std::vector<size_t> order(centres.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (centres.empty()) return order;
    Eigen::Vector3d lo = centres[0], hi = centres[0];
    for (const auto& c : centres) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
    }
    // One scale for every axis (a cube around the cameras): the curve's cells stay cubes, so
    // a long street is cut across its length, not into slabs along it.
    const double extent = (hi - lo).maxCoeff();
    const double cells = static_cast<double>((uint64_t{1} << kBitsPerAxis) - 1);
    std::vector<uint64_t> code(centres.size(), 0);
    for (size_t i = 0; i < centres.size(); ++i) {
        if (!(extent > 0)) break;
        for (int axis = 0; axis < 3; ++axis) {
            const double t = std::clamp((centres[i][axis] - lo[axis]) / extent, 0.0, 1.0);
            code[i] |= spread(static_cast<uint64_t>(std::floor(t * cells))) << axis;
        }
    }
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return code[a] != code[b] ? code[a] < code[b] : a < b;
    });
    return order;
}

std::vector<std::vector<size_t>> spatialPartition(std::span<const Eigen::Vector3d> centres,
                                                  size_t count) {
    const std::vector<size_t> order = spatialOrder(centres);
    const size_t n = order.size();
    std::vector<std::vector<size_t>> blocks(count);
    for (size_t b = 0; b < count; ++b) {
        blocks[b].assign(order.begin() + static_cast<long>(b * n / count),
                         order.begin() + static_cast<long>((b + 1) * n / count));
        std::sort(blocks[b].begin(), blocks[b].end());
    }
    return blocks;
}

}  // namespace tessera::baker

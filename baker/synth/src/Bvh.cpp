#include "synth/Bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::synth {
namespace {

constexpr uint32_t kLeafSize = 4;

// Slab test; returns the entry distance or +inf when the box is missed.
inline float boxEntry(const Vec3& lo, const Vec3& hi, const Vec3& origin, const Vec3& invDir,
                      float tMin, float tMax) {
    // Written out per axis: this is the innermost loop of the tracer.
    const float x0 = (lo.x - origin.x) * invDir.x, x1 = (hi.x - origin.x) * invDir.x;
    const float y0 = (lo.y - origin.y) * invDir.y, y1 = (hi.y - origin.y) * invDir.y;
    const float z0 = (lo.z - origin.z) * invDir.z, z1 = (hi.z - origin.z) * invDir.z;
    const float tNear =
        std::max(std::max(std::min(x0, x1), std::min(y0, y1)), std::max(std::min(z0, z1), tMin));
    const float tFar =
        std::min(std::min(std::max(x0, x1), std::max(y0, y1)), std::min(std::max(z0, z1), tMax));
    return tNear <= tFar ? tNear : std::numeric_limits<float>::infinity();
}

}  // namespace

void Bvh::build(const std::vector<Primitive>& primitives) {
    m_primitives = &primitives;
    m_indices.resize(primitives.size());
    std::vector<Vec3> centroids(primitives.size());
    for (uint32_t i = 0; i < primitives.size(); ++i) {
        m_indices[i] = i;
        Vec3 lo, hi;
        primitives[i].bounds(lo, hi);
        centroids[i] = (lo + hi) * 0.5f;
    }
    m_nodes.clear();
    m_nodes.reserve(primitives.size() * 2 / kLeafSize + 1);
    if (!primitives.empty()) buildNode(centroids, 0, static_cast<uint32_t>(primitives.size()));
}

uint32_t Bvh::buildNode(std::vector<Vec3>& centroids, uint32_t begin, uint32_t end) {
    const uint32_t index = static_cast<uint32_t>(m_nodes.size());
    m_nodes.push_back({});
    Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    Vec3 clo = lo, chi = hi;
    for (uint32_t i = begin; i < end; ++i) {
        Vec3 plo, phi;
        (*m_primitives)[m_indices[i]].bounds(plo, phi);
        lo = vmin(lo, plo);
        hi = vmax(hi, phi);
        clo = vmin(clo, centroids[m_indices[i]]);
        chi = vmax(chi, centroids[m_indices[i]]);
    }
    m_nodes[index].lo = lo;
    m_nodes[index].hi = hi;
    if (end - begin <= kLeafSize) {
        m_nodes[index].first = begin;
        m_nodes[index].count = end - begin;
        return index;
    }
    // Binned surface-area heuristic: big facade quads and tiny leaves mix in this scene,
    // and a median split would give leaves with huge bounds.
    constexpr int kBins = 16;
    auto area = [](const Vec3& a, const Vec3& b) {
        const Vec3 d = b - a;
        return d.x < 0 ? 0.0f : 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
    };
    float bestCost = std::numeric_limits<float>::infinity();
    int bestAxis = -1, bestBin = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const float extent = chi[axis] - clo[axis];
        if (extent <= 0) continue;
        Vec3 binLo[kBins], binHi[kBins];
        uint32_t binCount[kBins] = {};
        for (int b = 0; b < kBins; ++b) {
            binLo[b] = Vec3{1e30f, 1e30f, 1e30f};
            binHi[b] = Vec3{-1e30f, -1e30f, -1e30f};
        }
        for (uint32_t i = begin; i < end; ++i) {
            const int b = std::min(
                kBins - 1,
                static_cast<int>((centroids[m_indices[i]][axis] - clo[axis]) / extent * kBins));
            Vec3 plo, phi;
            (*m_primitives)[m_indices[i]].bounds(plo, phi);
            binLo[b] = vmin(binLo[b], plo);
            binHi[b] = vmax(binHi[b], phi);
            ++binCount[b];
        }
        // Sweep: cost of splitting after bin b.
        float rightArea[kBins];
        uint32_t rightCount[kBins];
        Vec3 lo2{1e30f, 1e30f, 1e30f}, hi2{-1e30f, -1e30f, -1e30f};
        uint32_t n = 0;
        for (int b = kBins - 1; b > 0; --b) {
            lo2 = vmin(lo2, binLo[b]);
            hi2 = vmax(hi2, binHi[b]);
            n += binCount[b];
            rightArea[b] = area(lo2, hi2);
            rightCount[b] = n;
        }
        lo2 = Vec3{1e30f, 1e30f, 1e30f};
        hi2 = Vec3{-1e30f, -1e30f, -1e30f};
        n = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            lo2 = vmin(lo2, binLo[b]);
            hi2 = vmax(hi2, binHi[b]);
            n += binCount[b];
            if (n == 0 || rightCount[b + 1] == 0) continue;
            const float cost = area(lo2, hi2) * n + rightArea[b + 1] * rightCount[b + 1];
            if (cost < bestCost) {
                bestCost = cost;
                bestAxis = axis;
                bestBin = b;
            }
        }
    }
    uint32_t mid = begin + (end - begin) / 2;
    if (bestAxis >= 0) {
        const float extent = chi[bestAxis] - clo[bestAxis];
        const auto split =
            std::partition(m_indices.begin() + begin, m_indices.begin() + end, [&](uint32_t i) {
                return std::min(kBins - 1,
                                static_cast<int>((centroids[i][bestAxis] - clo[bestAxis]) / extent *
                                                 kBins)) <= bestBin;
            });
        mid = static_cast<uint32_t>(split - m_indices.begin());
    }
    if (mid == begin || mid == end) {
        // All centroids in one bin: fall back to an index-ordered median split.
        mid = begin + (end - begin) / 2;
        const Vec3 extent = chi - clo;
        const int axis =
            extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        std::nth_element(m_indices.begin() + begin, m_indices.begin() + mid,
                         m_indices.begin() + end, [&](uint32_t a, uint32_t b) {
                             const float ca = centroids[a][axis], cb = centroids[b][axis];
                             return ca < cb || (ca == cb && a < b);
                         });
    }
    buildNode(centroids, begin, mid);
    const uint32_t right = buildNode(centroids, mid, end);
    m_nodes[index].first = right;
    m_nodes[index].count = 0;
    return index;
}

template <bool kAnyHit>
bool Bvh::traverse(const Ray& ray, float tMin, float tMax, Hit& hit) const {
    if (m_nodes.empty()) return false;
    const Vec3 invDir{1.0f / ray.dir.x, 1.0f / ray.dir.y, 1.0f / ray.dir.z};
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    bool found = false;
    float best = tMax;
    while (top > 0) {
        const Node& node = m_nodes[stack[--top]];
        if (boxEntry(node.lo, node.hi, ray.origin, invDir, tMin, best) ==
            std::numeric_limits<float>::infinity())
            continue;
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                Hit h;
                if (intersect((*m_primitives)[m_indices[i]], ray, tMin, best, h)) {
                    if constexpr (kAnyHit) return true;
                    // Equal distances: the lower primitive index wins, whatever the order.
                    if (h.t < best ||
                        (h.t == best && static_cast<int>(m_indices[i]) < hit.primitive)) {
                        best = h.t;
                        hit = h;
                        hit.primitive = static_cast<int>(m_indices[i]);
                        found = true;
                    }
                }
            }
            continue;
        }
        const uint32_t left = static_cast<uint32_t>(&node - m_nodes.data()) + 1;
        const uint32_t right = node.first;
        const float tl =
            boxEntry(m_nodes[left].lo, m_nodes[left].hi, ray.origin, invDir, tMin, best);
        const float tr =
            boxEntry(m_nodes[right].lo, m_nodes[right].hi, ray.origin, invDir, tMin, best);
        // Push the farther child first so the nearer one is visited first.
        if (tl <= tr) {
            if (tr != std::numeric_limits<float>::infinity()) stack[top++] = right;
            if (tl != std::numeric_limits<float>::infinity()) stack[top++] = left;
        } else {
            if (tl != std::numeric_limits<float>::infinity()) stack[top++] = left;
            stack[top++] = right;
        }
    }
    return found;
}

bool Bvh::closest(const Ray& ray, float tMin, float tMax, Hit& hit) const {
    hit.primitive = -1;
    return traverse<false>(ray, tMin, tMax, hit);
}

bool Bvh::occluded(const Ray& ray, float tMin, float tMax) const {
    Hit h;
    return traverse<true>(ray, tMin, tMax, h);
}

}  // namespace tessera::synth

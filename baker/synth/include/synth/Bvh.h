#pragma once
// A bounding-volume hierarchy over the scene's primitives (binned surface-area heuristic,
// small leaves). Built once, then read concurrently by every render thread.

#include <cstdint>
#include <vector>

#include "synth/Primitive.h"

namespace tessera::synth {

class Bvh {
public:
    // Reorders nothing: keeps its own index list into `primitives` (which must outlive it).
    void build(const std::vector<Primitive>& primitives);

    // Nearest hit in (tMin, tMax); hit.primitive is the index into the primitive list.
    bool closest(const Ray& ray, float tMin, float tMax, Hit& hit) const;
    // Any hit in (tMin, tMax): shadow and visibility rays.
    bool occluded(const Ray& ray, float tMin, float tMax) const;

    size_t nodeCount() const { return m_nodes.size(); }

private:
    struct Node {
        Vec3 lo, hi;
        uint32_t first = 0;  // leaf: first index in m_indices; inner: right child
        uint32_t count = 0;  // leaf: number of primitives; inner: 0 (left child = this + 1)
    };
    uint32_t buildNode(std::vector<Vec3>& centroids, uint32_t begin, uint32_t end);
    template <bool kAnyHit>
    bool traverse(const Ray& ray, float tMin, float tMax, Hit& hit) const;

    const std::vector<Primitive>* m_primitives = nullptr;
    std::vector<uint32_t> m_indices;
    std::vector<Node> m_nodes;
};

}  // namespace tessera::synth

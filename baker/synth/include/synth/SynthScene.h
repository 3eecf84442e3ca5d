#pragma once
// A synthetic scene ready to trace: the recipe's objects turned into primitives (boxes into
// faces with windows and doors, trees into a trunk and many leaf quads placed from the
// seed), a BVH over them, and the infinite ground plane traced analytically.

#include <cstdint>
#include <vector>

#include "synth/Bvh.h"
#include "synth/SceneRecipe.h"

namespace tessera::synth {

// What a ray sees: a surface (with its point, normal facing the ray, material and class)
// or the sky (infinitely far).
struct SurfaceHit {
    bool sky = true;
    float t = 0;
    Vec3 point;
    Vec3 normal;    // unit, facing the incoming ray
    Vec3 albedoUv;  // (u, v) in metres on the surface's texture frame; z unused
    int material = -1;
    uint32_t tint = 0;
    SurfaceClass surfaceClass = SurfaceClass::Sky;
};

class SynthScene {
public:
    SynthScene(SceneRecipe recipe, uint64_t seed);
    SynthScene(const SynthScene&) = delete;
    SynthScene& operator=(const SynthScene&) = delete;

    const SceneRecipe& recipe() const { return m_recipe; }
    size_t primitiveCount() const { return m_primitives.size(); }
    uint64_t seed() const { return m_seed; }

    SurfaceHit trace(const Ray& ray) const;
    // True when something lies on the ray strictly before maxT (shadows, visibility).
    bool occluded(const Ray& ray, float maxT) const;

private:
    void addBox(const BoxRecipe& box);
    void addTree(const TreeRecipe& tree, uint64_t treeSeed);
    uint16_t material(const std::string& name) const;

    SceneRecipe m_recipe;
    uint64_t m_seed;
    std::vector<Primitive> m_primitives;
    Bvh m_bvh;
};

}  // namespace tessera::synth

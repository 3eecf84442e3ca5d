#pragma once
// Procedural textures and lighting of the synthetic scenes: brick, plaster, paving, tiles,
// windows, doors, bark and leaves as albedo functions of the surface's metric (u, v); sun
// + ambient with optional hard shadows; car paint as a diffuse base plus a Fresnel-weighted
// reflection of the analytic environment, so its colour changes with the viewpoint.

#include "synth/SynthScene.h"

namespace tessera::synth {

// Linear RGB radiance seen along a ray (one sample, no recursion beyond the paint's
// environment lookup).
Vec3 shadeRay(const SynthScene& scene, const Ray& ray);
Vec3 shadeHit(const SynthScene& scene, const Ray& ray, const SurfaceHit& hit);

// The sky/background radiance for a direction (infinitely far).
Vec3 skyRadiance(const SceneRecipe& recipe, const Vec3& dir);

// Albedo of a material at metric texture coordinates.
Vec3 albedo(const MaterialRecipe& m, float u, float v, uint32_t tint, uint64_t seed);

}  // namespace tessera::synth

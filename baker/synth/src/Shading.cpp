#include "Shading.h"

#include <cmath>

namespace tessera::synth {
namespace {

constexpr float kMortar = 0.012f;  // joint width in metres (bricks, paving, tiles)

float cellHash(int64_t a, int64_t b, uint64_t seed) {
    return static_cast<float>(
               hashCombine(seed, hashCombine(static_cast<uint64_t>(a), static_cast<uint64_t>(b))) >>
               40) *
           (1.0f / 16777216.0f);
}

// Running-bond cells (bricks, tiles): returns true on a joint, else the cell's hash.
bool bondCell(float u, float v, float cu, float cv, float joint, float offset, uint64_t seed,
              float& h) {
    const float row = std::floor(v / cv);
    const float uu = u / cu + offset * row;
    const float col = std::floor(uu);
    const float lu = (uu - col) * cu, lv = (v / cv - row) * cv;
    if (lu < joint || lv < joint) return true;
    h = cellHash(static_cast<int64_t>(col), static_cast<int64_t>(row), seed);
    return false;
}

Vec3 scale(const Vec3& c, float f) {
    return c * std::max(0.0f, f);
}

}  // namespace

Vec3 albedo(const MaterialRecipe& m, float u, float v, uint32_t tint, uint64_t seed) {
    const float k = m.contrast;
    switch (m.pattern) {
        case Pattern::Brick: {
            float h = 0;
            if (bondCell(u, v, m.cellU, m.cellV, kMortar, 0.5f, seed, h))
                return scale(m.colour2, 1.0f + k * (fbm2(u * 40, v * 40, seed + 1, 2) - 0.5f));
            return scale(m.colour, 1.0f + k * 2.0f * (h - 0.5f) +
                                       k * (fbm2(u * 25, v * 25, seed + 2, 3) - 0.5f));
        }
        case Pattern::Tiles: {
            float h = 0;
            if (bondCell(u, v, m.cellU, m.cellV, kMortar * 1.5f, 0.37f, seed + 3, h))
                return m.colour2;
            return scale(lerp(m.colour, m.colour2, 0.35f * h),
                         1.0f + k * (fbm2(u * 12, v * 12, seed + 4, 3) - 0.5f));
        }
        case Pattern::Paving: {
            float h = 0;
            if (bondCell(u, v, m.cellU, m.cellV, kMortar, 0.0f, seed + 5, h)) return m.colour2;
            return scale(m.colour, 1.0f + k * 1.5f * (h - 0.5f) +
                                       k * (fbm2(u * 8, v * 8, seed + 6, 4) - 0.5f));
        }
        case Pattern::Plaster:
            return scale(m.colour, 1.0f + k * (fbm2(u * m.cellU, v * m.cellV, seed + 7, 3) - 0.5f));
        case Pattern::Window: {
            // Frame around the edges and a mullion cross; dark glass with a vertical gradient.
            const float frame = 0.07f;
            const float fu = std::fmod(u, m.cellU), fv = std::fmod(v, m.cellV);
            if (u < frame || v < frame || std::abs(fu - m.cellU * 0.5f) < frame * 0.5f ||
                std::abs(fv - m.cellV * 0.5f) < frame * 0.5f)
                return m.colour2;
            return scale(m.colour, 0.7f + 0.6f * fbm2(u * 2, v * 0.7f, seed + 8, 2));
        }
        case Pattern::Door: {
            const float pu = std::fmod(u, m.cellU), pv = std::fmod(v, m.cellV);
            if (pu < 0.05f || pv < 0.05f) return m.colour2;
            return scale(m.colour, 1.0f + k * (fbm2(u * 30, v * 3, seed + 9, 3) - 0.5f));
        }
        case Pattern::Bark:
            return scale(m.colour, 1.0f + k * (fbm2(u * 30, v * 4, seed + 10, 3) - 0.5f));
        case Pattern::Leaf: {
            const float h = static_cast<float>(tint >> 8) * (1.0f / 16777216.0f);
            return lerp(m.colour, m.colour2, h);
        }
        case Pattern::Paint:
            return m.colour;
    }
    return m.colour;
}

Vec3 skyRadiance(const SceneRecipe& recipe, const Vec3& dir) {
    if (dir.y <= 0) return recipe.sky.horizon;
    return lerp(recipe.sky.horizon, recipe.sky.zenith, std::sqrt(dir.y));
}

namespace {

// What a mirror direction sees: sky, a sun highlight, or the (uniform) ground below.
Vec3 environment(const SceneRecipe& r, const Vec3& dir) {
    if (dir.y < 0)
        return lerp(r.sky.horizon * 0.6f, r.sky.groundColour, std::min(1.0f, -dir.y * 4));
    const float sun = std::max(0.0f, dot(dir, r.light.sunDirection));
    return skyRadiance(r, dir) + r.light.sunColour * (4.0f * std::pow(sun, 300.0f));
}

}  // namespace

Vec3 shadeHit(const SynthScene& scene, const Ray& ray, const SurfaceHit& hit) {
    const SceneRecipe& r = scene.recipe();
    if (hit.sky) return skyRadiance(r, ray.dir);
    const MaterialRecipe& m = r.materials[static_cast<size_t>(hit.material)];
    const Vec3 a = albedo(m, hit.albedoUv.x, hit.albedoUv.y, hit.tint, scene.seed());
    float sun = dot(hit.normal, r.light.sunDirection);
    if (sun > 0 && r.light.shadows) {
        const Ray shadow{hit.point + hit.normal * 1e-3f, r.light.sunDirection};
        if (scene.occluded(shadow, 1e4f)) sun = 0;
    }
    Vec3 c = a * (r.light.ambient + r.light.sunColour * std::max(0.0f, sun));
    if (m.specular > 0) {
        // Schlick's Fresnel: grazing views reflect more, so the colour depends on the view.
        const float cosTheta = std::max(0.0f, -dot(ray.dir, hit.normal));
        const float f = m.specular + (1.0f - m.specular) * std::pow(1.0f - cosTheta, 5.0f);
        const Vec3 mirror = ray.dir - hit.normal * (2.0f * dot(ray.dir, hit.normal));
        c = c * (1.0f - f) + environment(r, mirror) * f;
    }
    return c;
}

Vec3 shadeRay(const SynthScene& scene, const Ray& ray) {
    return shadeHit(scene, ray, scene.trace(ray));
}

}  // namespace tessera::synth

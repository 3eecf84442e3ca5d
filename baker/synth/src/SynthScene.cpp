#include "synth/SynthScene.h"

#include <cassert>
#include <cmath>
#include <utility>

namespace tessera::synth {
namespace {

constexpr float kGroundMaxDistance = 400.0f;  // beyond this the ground fades into the sky
constexpr float kOpeningOffset = 0.02f;       // windows and doors sit just proud of the wall

}  // namespace

SynthScene::SynthScene(SceneRecipe recipe, uint64_t seed)
    : m_recipe(std::move(recipe)), m_seed(seed) {
    for (const BoxRecipe& box : m_recipe.boxes) addBox(box);
    for (const QuadRecipe& q : m_recipe.quads)
        m_primitives.push_back(Primitive::quad(q.origin, q.u, q.v, material(q.material)));
    for (size_t i = 0; i < m_recipe.trees.size(); ++i)
        addTree(m_recipe.trees[i], hashCombine(seed, 0x72ee0000ULL + i));
    for (const EllipsoidRecipe& e : m_recipe.ellipsoids)
        m_primitives.push_back(Primitive::ellipsoid(e.centre, e.radii, material(e.material)));
    m_bvh.build(m_primitives);
}

uint16_t SynthScene::material(const std::string& name) const {
    const int index = m_recipe.materialIndex(name);
    assert(index >= 0);  // the recipe parser checked every reference
    return static_cast<uint16_t>(index);
}

void SynthScene::addBox(const BoxRecipe& b) {
    const uint16_t m = material(b.material);
    const Vec3 d = b.max - b.min;
    const Vec3 ex{d.x, 0, 0}, ey{0, d.y, 0}, ez{0, 0, d.z};
    // Texture frames keep u horizontal and v vertical on walls, so brick rows are level.
    m_primitives.push_back(Primitive::quad(Vec3{b.min.x, b.min.y, b.max.z}, ex, ey, m));  // +z
    m_primitives.push_back(Primitive::quad(b.min, ex, ey, m));                            // -z
    m_primitives.push_back(Primitive::quad(b.min, ez, ey, m));                            // -x
    m_primitives.push_back(Primitive::quad(Vec3{b.max.x, b.min.y, b.min.z}, ez, ey, m));  // +x
    m_primitives.push_back(Primitive::quad(Vec3{b.min.x, b.max.y, b.min.z}, ex, ez, m));  // top
    m_primitives.push_back(Primitive::quad(b.min, ex, ez, m));                            // bottom

    const OpeningsRecipe& o = b.openings;
    const float z = b.max.z + kOpeningOffset;
    for (int r = 0; r < o.rows; ++r)
        for (int c = 0; c < o.columns; ++c) {
            const Vec3 origin{b.min.x + o.firstX + c * o.spacingX,
                              b.min.y + o.firstY + r * o.spacingY, z};
            m_primitives.push_back(Primitive::quad(
                origin, Vec3{o.width, 0, 0}, Vec3{0, o.height, 0}, material(o.windowMaterial)));
        }
    if (o.door)
        m_primitives.push_back(Primitive::quad(Vec3{b.min.x + o.doorX, b.min.y, z},
                                               Vec3{o.doorWidth, 0, 0}, Vec3{0, o.doorHeight, 0},
                                               material(o.doorMaterial)));
}

void SynthScene::addTree(const TreeRecipe& tree, uint64_t treeSeed) {
    const uint16_t bark = material(tree.trunkMaterial);
    const float w = tree.trunkWidth;
    const Vec3 lo{tree.base.x - w / 2, tree.base.y, tree.base.z - w / 2};
    const Vec3 ex{w, 0, 0}, ez{0, 0, w}, ey{0, tree.trunkHeight, 0};
    m_primitives.push_back(Primitive::quad(lo, ex, ey, bark));
    m_primitives.push_back(Primitive::quad(lo + ez, ex, ey, bark));
    m_primitives.push_back(Primitive::quad(lo, ez, ey, bark));
    m_primitives.push_back(Primitive::quad(lo + ex, ez, ey, bark));

    const uint16_t leaf = material(tree.leafMaterial);
    Rng rng(treeSeed);
    for (int i = 0; i < tree.leaves; ++i) {
        // Uniform in the crown ellipsoid by rejection; a random orientation and size.
        Vec3 p;
        do {
            p = Vec3{static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1)),
                     static_cast<float>(rng.uniform(-1, 1))};
        } while (dot(p, p) > 1.0f);
        const Vec3 centre = tree.crownCentre + p * tree.crownRadii;
        Vec3 n;
        do {
            n = Vec3{static_cast<float>(rng.normal()), static_cast<float>(rng.normal()),
                     static_cast<float>(rng.normal())};
        } while (dot(n, n) < 1e-6f);
        n = normalize(n);
        const Vec3 helper = std::abs(n.y) < 0.9f ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
        const Vec3 u = normalize(cross(helper, n));
        const Vec3 v = cross(n, u);
        const float size = tree.leafSize * static_cast<float>(rng.uniform(0.7, 1.3));
        const Vec3 eu = u * size, ev = v * (size * 0.7f);
        m_primitives.push_back(Primitive::quad(centre - (eu + ev) * 0.5f, eu, ev, leaf,
                                               QuadShape::Diamond,
                                               static_cast<uint32_t>(rng.next())));
    }
}

SurfaceHit SynthScene::trace(const Ray& ray) const {
    SurfaceHit out;
    float best = kGroundMaxDistance;
    Hit hit;
    const bool any = m_bvh.closest(ray, 1e-4f, best, hit);
    if (any) best = hit.t;
    // The ground plane y = groundHeight, seen from above only.
    bool ground = false;
    if (ray.dir.y < -1e-6f && ray.origin.y > m_recipe.groundHeight) {
        const float tg = (m_recipe.groundHeight - ray.origin.y) / ray.dir.y;
        if (tg < best) {
            best = tg;
            ground = true;
        }
    }
    if (!any && !ground) return out;
    out.sky = false;
    out.t = best;
    out.point = ray.origin + ray.dir * best;
    if (ground) {
        out.normal = Vec3{0, 1, 0};
        out.albedoUv = Vec3{out.point.x, out.point.z, 0};
        out.material = m_recipe.materialIndex(m_recipe.groundMaterial);
        out.tint = 0;
    } else {
        const Primitive& p = m_primitives[static_cast<size_t>(hit.primitive)];
        out.normal = normalAt(p, out.point);
        out.albedoUv = Vec3{hit.s * p.lenU, hit.q * p.lenV, 0};
        out.material = p.material;
        out.tint = p.tint;
    }
    if (dot(out.normal, ray.dir) > 0) out.normal = -out.normal;
    out.surfaceClass = m_recipe.materials[static_cast<size_t>(out.material)].surfaceClass;
    return out;
}

bool SynthScene::occluded(const Ray& ray, float maxT) const {
    if (m_bvh.occluded(ray, 1e-4f, maxT)) return true;
    if (ray.dir.y < -1e-6f && ray.origin.y > m_recipe.groundHeight + 1e-4f) {
        const float tg = (m_recipe.groundHeight - ray.origin.y) / ray.dir.y;
        if (tg < maxT - 1e-4f) return true;
    }
    return false;
}

}  // namespace tessera::synth

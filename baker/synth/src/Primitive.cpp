#include "synth/Primitive.h"

#include <cmath>

namespace tessera::synth {

Primitive Primitive::quad(Vec3 origin, Vec3 edgeU, Vec3 edgeV, uint16_t material, QuadShape shape,
                          uint32_t tint) {
    Primitive p;
    p.kind = PrimitiveKind::Quad;
    p.shape = shape;
    p.material = material;
    p.tint = tint;
    p.a = origin;
    p.u = edgeU;
    p.v = edgeV;
    p.n = normalize(cross(edgeU, edgeV));
    // Dual basis so that non-orthogonal parallelograms get exact (s, t).
    const Vec3 cu = cross(edgeV, p.n);
    const Vec3 cv = cross(p.n, edgeU);
    p.uDual = cu * (1.0f / dot(edgeU, cu));
    p.vDual = cv * (1.0f / dot(edgeV, cv));
    p.lenU = length(edgeU);
    p.lenV = length(edgeV);
    return p;
}

Primitive Primitive::ellipsoid(Vec3 centre, Vec3 radii, uint16_t material) {
    Primitive p;
    p.kind = PrimitiveKind::Ellipsoid;
    p.material = material;
    p.a = centre;
    p.u = radii;
    return p;
}

void Primitive::bounds(Vec3& lo, Vec3& hi) const {
    if (kind == PrimitiveKind::Ellipsoid) {
        lo = a - u;
        hi = a + u;
        return;
    }
    lo = vmin(vmin(a, a + u), vmin(a + v, a + u + v));
    hi = vmax(vmax(a, a + u), vmax(a + v, a + u + v));
}

bool intersect(const Primitive& p, const Ray& ray, float tMin, float tMax, Hit& hit) {
    if (p.kind == PrimitiveKind::Quad) {
        const float denom = dot(ray.dir, p.n);
        if (std::abs(denom) < 1e-8f) return false;
        const float t = dot(p.a - ray.origin, p.n) / denom;
        if (!(t > tMin && t < tMax)) return false;
        const Vec3 d = ray.origin + ray.dir * t - p.a;
        const float s = dot(d, p.uDual);
        const float q = dot(d, p.vDual);
        if (s < 0 || s > 1 || q < 0 || q > 1) return false;
        if (p.shape == QuadShape::Diamond && std::abs(s - 0.5f) + std::abs(q - 0.5f) > 0.5f)
            return false;
        hit.t = t;
        hit.s = s;
        hit.q = q;
        return true;
    }
    // Ellipsoid: scale space so it becomes the unit sphere; t is unchanged by the scaling.
    const Vec3 inv{1.0f / p.u.x, 1.0f / p.u.y, 1.0f / p.u.z};
    const Vec3 o = (ray.origin - p.a) * inv;
    const Vec3 d = ray.dir * inv;
    const float A = dot(d, d);
    const float B = dot(o, d);
    const float C = dot(o, o) - 1.0f;
    const float disc = B * B - A * C;
    if (disc < 0) return false;
    const float sq = std::sqrt(disc);
    float t = (-B - sq) / A;
    if (!(t > tMin)) t = (-B + sq) / A;
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.s = 0;
    hit.q = 0;
    return true;
}

Vec3 normalAt(const Primitive& p, const Vec3& point) {
    if (p.kind == PrimitiveKind::Quad) return p.n;
    const Vec3 d = point - p.a;
    return normalize(Vec3{d.x / (p.u.x * p.u.x), d.y / (p.u.y * p.u.y), d.z / (p.u.z * p.u.z)});
}

}  // namespace tessera::synth

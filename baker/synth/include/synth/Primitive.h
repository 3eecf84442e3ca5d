#pragma once
// The two primitive kinds of the synthetic scenes: parallelograms (facade faces, windows,
// leaves; optionally cut to a diamond for leaves) and axis-aligned ellipsoids (the glossy
// car-like object). Ray intersection is exact, so depth maps are exact ground truth.

#include <cstdint>

#include "synth/SynthMath.h"

namespace tessera::synth {

enum class PrimitiveKind : uint8_t { Quad, Ellipsoid };
enum class QuadShape : uint8_t { Full, Diamond };

struct Primitive {
    PrimitiveKind kind = PrimitiveKind::Quad;
    QuadShape shape = QuadShape::Full;
    uint16_t material = 0;
    uint32_t tint = 0;  // per-primitive random bits (leaf colour, brick offsets)
    Vec3 a;             // quad origin / ellipsoid centre
    Vec3 u, v;          // quad edges / (u = ellipsoid radii)
    Vec3 n;             // quad unit normal
    Vec3 uDual, vDual;  // s = dot(p - a, uDual), t = dot(p - a, vDual)
    float lenU = 1, lenV = 1;

    static Primitive quad(Vec3 origin, Vec3 edgeU, Vec3 edgeV, uint16_t material,
                          QuadShape shape = QuadShape::Full, uint32_t tint = 0);
    static Primitive ellipsoid(Vec3 centre, Vec3 radii, uint16_t material);

    void bounds(Vec3& lo, Vec3& hi) const;
};

// Where a ray met a primitive: distance, and texture coordinates in metres on quads.
struct Hit {
    float t = 0;
    int primitive = -1;  // -1: the ground plane
    float s = 0, q = 0;  // quad parameters in [0, 1]
};

// Intersects a ray with one primitive for t in (tMin, tMax); fills hit.t, s, q when found.
bool intersect(const Primitive& p, const Ray& ray, float tMin, float tMax, Hit& hit);

// The unit surface normal at a hit point (not yet flipped towards the viewer).
Vec3 normalAt(const Primitive& p, const Vec3& point);

}  // namespace tessera::synth

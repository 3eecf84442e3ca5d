#include "tessera/ibr/BlendWeights.h"

#include <algorithm>
#include <cmath>

namespace tessera::ibr {
namespace {

float length(const Vec3f& v) {
    return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}
Vec3f sub(const Vec3f& a, const Vec3f& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
float dot(const Vec3f& a, const Vec3f& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace

float blendPenalty(const Vec3f& point, const Vec3f& inputCentre, const Vec3f& novelCentre,
                   float resolutionWeight) {
    const Vec3f toInput = sub(inputCentre, point);
    const Vec3f toNovel = sub(novelCentre, point);
    const float di = length(toInput), dn = length(toNovel);
    float angle = 0.0f;
    if (di > 0.0f && dn > 0.0f)
        angle = std::acos(std::clamp(dot(toInput, toNovel) / (di * dn), -1.0f, 1.0f));
    const float resolution = di > 0.0f ? std::max(0.0f, di - dn) / di : 0.0f;
    return angle + resolutionWeight * resolution;
}

float epipoleFactor(float penalty) {
    // The floor keeps the factor finite at a view's own camera (P = 0): 50001 there.
    return 1.0f + kEpipolePenalty / std::max(penalty, 1e-6f);
}

int blendWeights(const float* penalties, int count, int k, float* weights, const float* confidence) {
    count = std::clamp(count, 0, kMaxBlendViews);
    if (count == 0) return 0;
    k = std::clamp(k, 1, count);
    // Rank by (penalty, index): a selection sort, as a shader would do on <= 8 entries.
    std::array<int, kMaxBlendViews> order{};
    for (int i = 0; i < count; ++i) order[std::size_t(i)] = i;
    for (int i = 0; i < count; ++i)
        for (int j = i + 1; j < count; ++j) {
            const int a = order[std::size_t(i)], b = order[std::size_t(j)];
            if (penalties[b] < penalties[a] || (penalties[b] == penalties[a] && b < a))
                std::swap(order[std::size_t(i)], order[std::size_t(j)]);
        }
    const float thresh = k < count ? penalties[order[std::size_t(k)]]
                                   : penalties[order[std::size_t(count - 1)]] + 1e-3f;
    float sum = 0.0f;
    for (int i = 0; i < count; ++i) weights[i] = 0.0f;
    for (int r = 0; r < k; ++r) {
        const int i = order[std::size_t(r)];
        float w = thresh > 0.0f ? std::max(0.0f, 1.0f - penalties[i] / thresh) *
                                      epipoleFactor(penalties[i])
                                : 0.0f;
        if (confidence) w *= confidence[i];
        weights[i] = w;
        sum += w;
    }
    if (!(sum > 0.0f)) {
        // Equal penalties: the views tied with the best share equally.
        const float best = penalties[order[0]];
        for (int r = 0; r < k; ++r) {
            const int i = order[std::size_t(r)];
            weights[i] = penalties[i] == best ? 1.0f : 0.0f;
            sum += weights[i];
        }
    }
    int nonZero = 0;
    for (int i = 0; i < count; ++i) {
        weights[i] /= sum;
        if (weights[i] > 0.0f) ++nonZero;
    }
    return nonZero;
}

float blendConfidence(float rmsError) {
    if (!(rmsError >= 0.0f)) return 1.0f;
    return std::exp(-rmsError * rmsError / kConfidenceMse);
}

float blendOpacity(const float* weights, const float* confidence, const float* penalties, int count) {
    float opacity = 0.0f;
    for (int i = 0; i < count; ++i) {
        if (!(weights[i] > 0.0f)) continue;
        const float fade = std::min(1.0f, std::max(0.0f, penalties[i]) / kOpacityFadePenalty);
        opacity = std::max(opacity, 1.0f - (1.0f - confidence[i]) * fade);
    }
    return opacity;
}

float blendAgreement(const float* weights, const Vec3f* colours, int count, const Vec3f* exposures) {
    constexpr float kLeast = 1e-3f;  // as the shader: an exposure of 0 divides by this
    std::array<Vec3f, kMaxBlendViews> even{};
    Vec3f mean;
    for (int i = 0; i < count && i < kMaxBlendViews; ++i) {
        const Vec3f e = exposures ? exposures[i] : Vec3f{1.0f, 1.0f, 1.0f};
        even[i] = {colours[i].x / std::max(e.x, kLeast), colours[i].y / std::max(e.y, kLeast),
                   colours[i].z / std::max(e.z, kLeast)};
        mean.x += weights[i] * even[i].x;
        mean.y += weights[i] * even[i].y;
        mean.z += weights[i] * even[i].z;
    }
    float spread = 0.0f;
    for (int i = 0; i < count && i < kMaxBlendViews; ++i) {
        const float dx = even[i].x - mean.x, dy = even[i].y - mean.y, dz = even[i].z - mean.z;
        spread += weights[i] * (dx * dx + dy * dy + dz * dz);
    }
    return std::exp(-spread / (3.0f * kAgreementMse));
}

float loneViewOpacity(float penalty) {
    const float fade = std::min(1.0f, std::max(0.0f, penalty) / kOpacityFadePenalty);
    return 1.0f - (1.0f - kLoneViewOpacity) * fade;
}

int blendConfidenceCode(float rmsError) {
    const float c = blendConfidence(rmsError);
    return std::clamp(int(std::lround(c * float(kFullConfidenceCode))), 1, kFullConfidenceCode);
}

namespace {

constexpr float kUncovered = 1e30f;

// Whether another of the count layers agrees with layer i's depth (within the tolerance).
bool agreedOn(const float* depths, int count, int i, float tolerance) {
    const float d = depths[i];
    int support = 0;  // the layers that agree with d, itself included
    for (int j = 0; j < count; ++j)
        if (std::abs(depths[j] - d) <= tolerance * std::min(depths[j], d)) ++support;
    return support >= 2;
}

}  // namespace

float blendSurfaceDepth(const float* depths, int count, float tolerance) {
    count = std::clamp(count, 0, kMaxBlendViews);
    float nearest = kUncovered, surface = kUncovered;
    for (int i = 0; i < count; ++i) {
        const float d = depths[i];
        if (!(d < kUncovered)) continue;
        nearest = std::min(nearest, d);
        if (agreedOn(depths, count, i, tolerance)) surface = std::min(surface, d);
    }
    return surface < kUncovered ? surface : nearest;
}

bool seesPast(float viewNearest, float pointDepth, float tolerance) {
    return viewNearest >= 0.0f && viewNearest > pointDepth * (1.0f + tolerance);
}

int refutingViews(int layers) { return std::max(kRefutingViews, (layers - 1) / 2); }

bool refutedFragment(int viewsSeeingPast, int layers, float confidence) {
    return viewsSeeingPast >= refutingViews(layers) && confidence < kRefutableConfidence;
}

float blendVisibleSurfaceDepth(const float* depths, int count, float tolerance,
                               const bool* refuted) {
    count = std::clamp(count, 0, kMaxBlendViews);
    float surface = blendSurfaceDepth(depths, count, tolerance);
    if (!(surface < kUncovered)) return surface;
    const float limit = surface * (1.0f + tolerance);
    bool conflict = false;
    for (int i = 0; i < count; ++i)
        conflict = conflict || depths[i] < surface || (depths[i] > limit && depths[i] < kUncovered);
    if (!conflict) return surface;
    float agreed = kUncovered, lone = kUncovered;
    for (int i = 0; i < count; ++i) {
        const float d = depths[i];
        if (!(d < kUncovered) || refuted[i]) continue;
        // As blendSurfaceDepth: every layer counts towards agreement, refuted or not.
        float& best = agreedOn(depths, count, i, tolerance) ? agreed : lone;
        best = std::min(best, d);
    }
    return agreed < kUncovered ? agreed : lone < kUncovered ? lone : surface;
}

}  // namespace tessera::ibr

#pragma once
// Stage 4 of the bake: depth synthesis for superpixels with too few real samples (by
// default those without any; targetFraction below) (Chaurasia et al. 2013;
// docs/baking.md).
//
// For each target superpixel: the candidateCount sample-bearing superpixels nearest in
// Lab-histogram chi2; Dijkstra over the adjacency graph (edge weight = chi2 of the two
// adjacent superpixels) picks the sourceCount candidates with the smallest path cost; if the
// sources' median inverse depths agree (max/min <= maxInverseDepthRatio), synthetic samples
// are placed on a jittered grid inside the target, each depth interpolated in inverse depth
// from the sources by inverse-squared image distance to the sources' centroids (smooth
// inside the target, and nearer sources count more).
//
// Sky: a target that got no depth, touches the top border and has a sky-like mean colour
// (bright: L* >= skyMinLightness, and not warm: b* <= skyMaxYellow, i.e. blue or grey) gets
// synthetic samples at skyDepthScale x the view's 95th-percentile real depth, flagged sky.
//
// Parallel over targets (TBB); each target's result depends only on the inputs, so the
// output is identical whatever the thread count. Pure function of its inputs; safe for
// untrusted data (inconsistent inputs or options are an Error, never a crash).

#include "stages/DepthSamples.h"
#include "stages/Superpixels.h"

#include <tessera/core/Result.h>

#include <array>
#include <cstdint>
#include <vector>

namespace tessera::baker {

struct DepthSynthesisOptions {
    // A superpixel is a target when it has fewer real samples than
    // max(targetFraction * pixelCount, minRealSamples). The literature's 0.005 of the pixels
    // (for sparse SfM points) lets the synthetic samples outvote a superpixel's own few real
    // ones; 0 synthesises depth only for superpixels without any real sample, which renders
    // better on sparse and densified captures alike (docs/quality-decomposition.md).
    double targetFraction = 0.0;
    int minRealSamples = 1;
    int candidateCount = 40;
    int sourceCount = 3;
    // Bounded Dijkstra: give up (no depth) after settling this many superpixels (600 is a
    // radius of about 14 superpixels: sources farther away are unlikely to be the same
    // surface, and the bound keeps a target in a large sample-free area cheap).
    int maxSearchNodes = 600;
    // Sources disagree when the ratio of their largest to smallest median inverse depth
    // exceeds this; the target is then left without depth.
    double maxInverseDepthRatio = 2.0;
    double pixelsPerSample = 150;
    int minSyntheticSamples = 15;
    bool skyEnabled = true;
    double skyDepthScale = 10.0;
    float skyMinLightness = 60.0f;
    float skyMaxYellow = 5.0f;
};

enum class SynthesisStatus : std::uint8_t {
    NotTarget,     // enough real samples
    Synthesised,   // synthetic samples from its sources
    NoSources,     // fewer than sourceCount candidates reachable within the search bound
    Inconsistent,  // the sources' depths disagree
    Sky,           // far depth given by the sky rule
};

// What synthesis did with a view's superpixels (or, summed, a bake's), for the bake's report:
// the targets by outcome, which add up to `targets`.
struct SynthesisCounts {
    uint64_t superpixels = 0, targets = 0, synthesised = 0, sky = 0, noSources = 0, inconsistent = 0;
    SynthesisCounts& operator+=(const SynthesisCounts& other);
    bool operator==(const SynthesisCounts&) const = default;
};

struct DepthSynthesisResult {
    // Per superpixel: the synthetic samples (flagged synthetic, pointId kSyntheticPointId).
    std::vector<std::vector<DepthSample>> synthetic;
    std::vector<SynthesisStatus> status;
    // Per superpixel: the chosen sources (-1 where unused), in increasing path cost.
    std::vector<std::array<int, 3>> sources;
    SynthesisCounts counts;  // `status` tallied
    double seconds = 0;
};

// Errors: sample lists that do not match the superpixels; options out of range.
Result<DepthSynthesisResult> synthesiseDepth(const SuperpixelResult& superpixels,
                                             const DepthSampleResult& samples,
                                             const DepthSynthesisOptions& options = {});

}  // namespace tessera::baker

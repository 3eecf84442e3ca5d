#include "stages/DepthSynthesis.h"

#include "JitteredGrid.h"
#include "SourceSearch.h"
#include "StageTimer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace tessera::baker {

namespace {

Status checkInputs(const SuperpixelResult& sp, const DepthSampleResult& samples,
                   const DepthSynthesisOptions& o) {
    if (samples.samples.size() != sp.superpixels.size() ||
        samples.medianDepth.size() != sp.superpixels.size())
        return makeError("depth synthesis: {} sample lists for {} superpixels",
                         samples.samples.size(), sp.superpixels.size());
    if (sp.neighbours.size() != sp.superpixels.size())
        return makeError("depth synthesis: adjacency graph does not match the superpixels");
    const int n = sp.count();
    for (int id = 0; id < n; ++id) {
        const Superpixel& s = sp.superpixels[id];
        if (s.x0 < 0 || s.y0 < 0 || s.x1 > sp.labels.cols || s.y1 > sp.labels.rows ||
            s.x0 >= s.x1 || s.y0 >= s.y1 || s.pixelCount <= 0)
            return makeError("depth synthesis: superpixel {} has a bad bounding box", id);
        for (int b : sp.neighbours[id])
            if (b < 0 || b >= n)
                return makeError("depth synthesis: superpixel {} has neighbour {}, outside 0..{}",
                                 id, b, n - 1);
    }
    if (sp.labels.type() != CV_32S) return makeError("depth synthesis: label map is not CV_32S");
    if (!(o.targetFraction >= 0) || o.minRealSamples < 0)
        return makeError("depth synthesis: negative target threshold");
    if (o.candidateCount < 1 || o.sourceCount < 1 || o.sourceCount > 3 || o.maxSearchNodes < 1)
        return makeError(
            "depth synthesis: candidate count, source count (1..3) and search "
            "bound must be positive");
    if (!(o.maxInverseDepthRatio >= 1))
        return makeError("depth synthesis: max inverse depth ratio {} < 1", o.maxInverseDepthRatio);
    if (!(o.pixelsPerSample > 0) || o.minSyntheticSamples < 1)
        return makeError("depth synthesis: sample density must be positive");
    if (o.skyEnabled && !(o.skyDepthScale > 0))
        return makeError("depth synthesis: sky depth scale {} is not positive", o.skyDepthScale);
    return {};
}

bool isTarget(const Superpixel& s, int realCount, const DepthSynthesisOptions& o) {
    const double needed = std::max(o.targetFraction * s.pixelCount, double(o.minRealSamples));
    return realCount < needed;
}

// 95th percentile of all real depths of the view, the reference for the sky's far depth;
// 0 without samples.
double farReferenceDepth(const DepthSampleResult& samples) {
    std::vector<double> depths;
    for (const auto& list : samples.samples)
        for (const DepthSample& s : list) depths.push_back(s.depth);
    if (depths.empty()) return 0;
    const size_t k = std::min(depths.size() - 1, static_cast<size_t>(0.95 * double(depths.size())));
    std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(k), depths.end());
    return depths[k];
}

struct TargetOutcome {
    SynthesisStatus status = SynthesisStatus::NoSources;
    std::array<int, 3> sources{-1, -1, -1};
    std::vector<DepthSample> synthetic;
};

int syntheticCount(const Superpixel& s, const DepthSynthesisOptions& o) {
    return std::max(o.minSyntheticSamples,
                    static_cast<int>(std::lround(s.pixelCount / o.pixelsPerSample)));
}

bool looksLikeSky(const Superpixel& s, const DepthSynthesisOptions& o) {
    return s.y0 == 0 && s.meanLab.x() >= o.skyMinLightness && s.meanLab.z() <= o.skyMaxYellow;
}

}  // namespace

Result<DepthSynthesisResult> synthesiseDepth(const SuperpixelResult& sp,
                                             const DepthSampleResult& samples,
                                             const DepthSynthesisOptions& o) {
    StageTimer timer;
    if (Status s = checkInputs(sp, samples, o); !s) return s.error();
    const int n = sp.count();

    std::vector<int> targets, pool;  // pool: sample-bearing superpixels (non-targets)
    for (int id = 0; id < n; ++id) {
        if (isTarget(sp.superpixels[id], samples.count(id), o)) {
            targets.push_back(id);
        } else if (samples.count(id) > 0 && std::isfinite(samples.medianDepth[id]) &&
                   samples.medianDepth[id] > 0) {
            pool.push_back(id);  // only usable depths can be sources
        }
    }
    const std::vector<std::vector<float>> weights = adjacencyWeights(sp);
    const double skyDepth = o.skyDepthScale * farReferenceDepth(samples);
    const SourceSearchParams params{o.candidateCount, o.sourceCount, o.maxSearchNodes};

    std::vector<TargetOutcome> outcomes(targets.size());
    tbb::enumerable_thread_specific<SourceSearchScratch> scratches;
    // Each task writes only outcomes[t], computed from the inputs alone: the result does not
    // depend on scheduling.
    tbb::parallel_for(tbb::blocked_range<size_t>(0, targets.size()), [&](const auto& range) {
        SourceSearchScratch& scratch = scratches.local();
        for (size_t t = range.begin(); t != range.end(); ++t) {
            const int id = targets[t];
            const Superpixel& s = sp.superpixels[id];
            TargetOutcome& out = outcomes[t];
            const std::vector<int> candidates =
                histogramCandidates(sp, id, pool, o.candidateCount, scratch);
            const std::vector<int> sources =
                shortestPathSources(sp, weights, id, candidates, params, scratch);
            std::copy(sources.begin(), sources.end(), out.sources.begin());
            if (static_cast<int>(sources.size()) == o.sourceCount) {
                double lo = INFINITY, hi = 0;
                for (int src : sources) {
                    const double inv = 1.0 / samples.medianDepth[src];
                    lo = std::min(lo, inv);
                    hi = std::max(hi, inv);
                }
                out.status = hi > o.maxInverseDepthRatio * lo ? SynthesisStatus::Inconsistent
                                                              : SynthesisStatus::Synthesised;
            }
            if (out.status == SynthesisStatus::Synthesised) {
                for (const Eigen::Vector2d& p :
                     jitteredGridPositions(sp.labels, s, id, syntheticCount(s, o))) {
                    // Inverse-squared-distance weights (at least 1 px) over the sources'
                    // median inverse depths: interpolating in inverse depth is what keeps
                    // the result correct in perspective.
                    double sumW = 0, sumInv = 0;
                    for (int src : sources) {
                        const double d2 = (p - sp.superpixels[src].centroid).squaredNorm();
                        const double w = 1.0 / std::max(d2, 1.0);
                        sumW += w;
                        sumInv += w / samples.medianDepth[src];
                    }
                    out.synthetic.push_back(DepthSample{p, sumW / sumInv, kSyntheticPointId, true});
                }
            } else if (o.skyEnabled && skyDepth > 0 && looksLikeSky(s, o)) {
                out.status = SynthesisStatus::Sky;
                for (const Eigen::Vector2d& p :
                     jitteredGridPositions(sp.labels, s, id, syntheticCount(s, o)))
                    out.synthetic.push_back(DepthSample{p, skyDepth, kSyntheticPointId, true});
            }
        }
    });

    DepthSynthesisResult result;
    result.synthetic.resize(n);
    result.status.assign(n, SynthesisStatus::NotTarget);
    result.sources.assign(n, {-1, -1, -1});
    SynthesisCounts& counts = result.counts;
    counts.superpixels = static_cast<uint64_t>(n);
    counts.targets = targets.size();
    for (size_t t = 0; t < targets.size(); ++t) {
        const int id = targets[t];
        result.status[id] = outcomes[t].status;
        result.sources[id] = outcomes[t].sources;
        result.synthetic[id] = std::move(outcomes[t].synthetic);
        switch (outcomes[t].status) {
            case SynthesisStatus::Synthesised:
                ++counts.synthesised;
                break;
            case SynthesisStatus::NoSources:
                ++counts.noSources;
                break;
            case SynthesisStatus::Inconsistent:
                ++counts.inconsistent;
                break;
            case SynthesisStatus::Sky:
                ++counts.sky;
                break;
            case SynthesisStatus::NotTarget:
                break;
        }
    }
    result.seconds = timer.seconds();
    return result;
}

SynthesisCounts& SynthesisCounts::operator+=(const SynthesisCounts& other) {
    superpixels += other.superpixels;
    targets += other.targets;
    synthesised += other.synthesised;
    sky += other.sky;
    noSources += other.noSources;
    inconsistent += other.inconsistent;
    return *this;
}

}  // namespace tessera::baker

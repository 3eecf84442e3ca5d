#include "bake/Exposure.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::baker {
namespace {

// A colour channel mean below or above these says nothing of the gain: clipped.
constexpr float kDarkest = 6.0f;
constexpr float kBrightest = 249.0f;
constexpr int kHalfBox = 2;  // the 5x5 mean

float median(std::vector<float>& v) {
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + mid, v.end());
    const float upper = v[mid];
    if (v.size() % 2) return upper;
    return 0.5f * (upper + *std::max_element(v.begin(), v.begin() + mid));
}

using Entry = ExposureSamples::Entry;

// A point id's bits mixed (splitmix64's finaliser): consecutive ids, as a model numbers its
// points, fall evenly on both sides of every threshold.
std::uint64_t mixed(std::uint64_t x) {
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

constexpr int kMaxLevel = 63;

}  // namespace

std::vector<TrackColour> sampleTrackColours(const cv::Mat& bgr, const std::vector<PointObservation>& observations) {
    std::vector<TrackColour> out;
    if (bgr.empty() || bgr.type() != CV_8UC3) return out;
    for (const PointObservation& o : observations) {
        if (o.views != 0) continue;  // a dense point: the tracks say enough
        if (!std::isfinite(o.pixel.x()) || !std::isfinite(o.pixel.y())) continue;
        // Pixel centres at integer + 0.5 (ibr::Camera).
        const int x = static_cast<int>(std::floor(o.pixel.x())), y = static_cast<int>(std::floor(o.pixel.y()));
        if (x < kHalfBox || y < kHalfBox || x + kHalfBox >= bgr.cols || y + kHalfBox >= bgr.rows) continue;
        std::array<float, 3> sum{};
        for (int dy = -kHalfBox; dy <= kHalfBox; ++dy) {
            const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y + dy);
            for (int dx = -kHalfBox; dx <= kHalfBox; ++dx)
                for (int c = 0; c < 3; ++c) sum[c] += row[x + dx][2 - c];  // BGR -> RGB
        }
        TrackColour t{o.pointId, {}};
        bool usable = true;
        for (int c = 0; c < 3; ++c) {
            t.rgb[c] = sum[c] / float((2 * kHalfBox + 1) * (2 * kHalfBox + 1));
            usable = usable && t.rgb[c] >= kDarkest && t.rgb[c] <= kBrightest;
        }
        if (usable) out.push_back(t);
    }
    return out;
}

ExposureSamples::ExposureSamples(size_t maxSamples) : maxSamples_(std::max<size_t>(1, maxSamples)) {}

bool ExposureSamples::kept(std::uint64_t pointId) const {
    return level_ == 0 || (mixed(pointId) >> (64 - level_)) == 0;
}

void ExposureSamples::raiseLevel() {
    ++level_;
    std::erase_if(entries_, [&](const Entry& e) { return !kept(e.pointId); });
}

void ExposureSamples::add(uint32_t view, const std::vector<TrackColour>& colours) {
    std::lock_guard lock(mutex_);
    for (const TrackColour& t : colours) {
        if (!kept(t.pointId)) continue;
        // Grown to the budget at most: doubling past it would hold twice the budget's bytes.
        if (entries_.size() == entries_.capacity() && 2 * entries_.capacity() > maxSamples_)
            entries_.reserve(maxSamples_ + 1);
        entries_.push_back({t.pointId, view, {std::log(t.rgb[0]), std::log(t.rgb[1]), std::log(t.rgb[2])}});
        if (entries_.size() > maxSamples_ && level_ < kMaxLevel) raiseLevel();
    }
}

std::vector<Exposure> solveExposure(const std::vector<std::vector<TrackColour>>& colours,
                                    const ExposureOptions& options) {
    ExposureSamples samples(options.maxSamples);
    for (uint32_t v = 0; v < colours.size(); ++v) samples.add(v, colours[v]);
    return std::move(samples).solve(colours.size(), options);
}

std::vector<Exposure> ExposureSamples::solve(size_t views, const ExposureOptions& options) && {
    std::vector<Entry> entries = std::move(entries_);
    entries_.clear();
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return a.pointId != b.pointId ? a.pointId < b.pointId : a.view < b.view;
    });
    // Tracks as [begin, end) ranges of entries, those seen by three views or more.
    std::vector<std::pair<size_t, size_t>> tracks;
    for (size_t i = 0; i < entries.size();) {
        size_t j = i + 1;
        while (j < entries.size() && entries[j].pointId == entries[i].pointId) ++j;
        if (j - i >= 3) tracks.emplace_back(i, j);
        i = j;
    }
    const float limit = std::log(std::max(1.0f, options.maxRatio));
    std::vector<std::array<float, 3>> logGain(views, std::array<float, 3>{});
    std::vector<std::array<std::vector<float>, 3>> residuals(views);
    std::vector<float> corrected, sorted;
    std::vector<size_t> order, rank;
    for (int round = 0; round < options.rounds; ++round) {
        for (auto& r : residuals)
            for (auto& c : r) c.clear();
        for (const auto& [begin, end] : tracks) {
            const size_t k = end - begin;
            for (int c = 0; c < 3; ++c) {
                // The median of the others' corrected colours for each entry, from one sort
                // of the track: leaving out the entry at sorted position r shifts the ranks
                // above it by one. O(k log k) per track, not O(k^2): a track a hundred
                // photos see costs little more than a short one.
                corrected.resize(k);
                for (size_t j = 0; j < k; ++j)
                    corrected[j] = entries[begin + j].logRgb[c] - logGain[entries[begin + j].view][c];
                order.resize(k);
                std::iota(order.begin(), order.end(), size_t{0});
                std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
                    return corrected[a] != corrected[b] ? corrected[a] < corrected[b] : a < b;
                });
                sorted.resize(k);
                rank.resize(k);
                for (size_t p = 0; p < k; ++p) sorted[p] = corrected[order[p]], rank[order[p]] = p;
                const size_t n = k - 1;  // the others
                for (size_t j = 0; j < k; ++j) {
                    const size_t r = rank[j];
                    auto at = [&](size_t m) { return sorted[m < r ? m : m + 1]; };
                    const float others = n % 2 ? at(n / 2) : 0.5f * (at(n / 2) + at(n / 2 - 1));
                    const Entry& e = entries[begin + j];
                    residuals[e.view][c].push_back(e.logRgb[c] - others);
                }
            }
        }
        std::vector<std::array<float, 3>> next(views, std::array<float, 3>{});
        std::vector<char> estimated(views, 0);
        for (size_t v = 0; v < views; ++v) {
            if (residuals[v][0].size() < size_t(std::max(1, options.minTracks))) continue;
            estimated[v] = 1;
            for (int c = 0; c < 3; ++c) next[v][c] = median(residuals[v][c]);
        }
        // The gauge: the median estimated view has exposure 1.
        for (int c = 0; c < 3; ++c) {
            std::vector<float> all;
            for (size_t v = 0; v < views; ++v)
                if (estimated[v]) all.push_back(next[v][c]);
            const float centre = all.empty() ? 0.0f : median(all);
            for (size_t v = 0; v < views; ++v)
                next[v][c] = estimated[v] ? std::clamp(next[v][c] - centre, -limit, limit) : 0.0f;
        }
        logGain = std::move(next);
    }
    std::vector<Exposure> out(views);
    for (size_t v = 0; v < views; ++v)
        for (int c = 0; c < 3; ++c) out[v][c] = std::exp(logGain[v][c]);
    return out;
}

Result<std::vector<Exposure>> estimateExposure(const Capture& capture, const ExposureOptions& options) {
    const size_t n = capture.views.size();
    ExposureSamples samples(options.maxSamples);
    std::vector<std::optional<Error>> errors(n);
    Progress progress("exposure", n, "views");
    tbb::parallel_for(size_t{0}, n, [&](size_t v) {
        const InputView& view = capture.views[v];
        auto image = view.image.empty() ? loadImage(view) : Result<cv::Mat>(view.image);
        auto observations = loadObservations(view);
        if (!image) errors[v] = image.error();
        else if (!observations) errors[v] = observations.error().withContext(view.name);
        else samples.add(static_cast<uint32_t>(v), sampleTrackColours(*image, *observations));
        progress.advance();
    });
    progress.finish();
    for (auto& e : errors)
        if (e) return *e;
    if (samples.level() > 0)
        logInfo("exposure: {} track colours from the points of hash level {} (1 in {})", samples.size(),
                samples.level(), uint64_t{1} << samples.level());
    return std::move(samples).solve(n, options);
}

}  // namespace tessera::baker

#include "bake/Bake.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <sys/resource.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include "ViewWork.h"
#include "bake/BakeSchedule.h"
#include "bake/Exposure.h"
#include "bake/SuperpixelScale.h"
#include "import/MemoryBudget.h"
#include "package/PackStream.h"
#include "shard/SpatialOrder.h"
#include "tessera/core/Hash.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::baker {
namespace fs = std::filesystem;

nlohmann::json BakeOptions::toJson() const {
    const char* slic[] = {"slic", "slico", "mslic"};
    return {
        {"max_size", import.maxSize},
        {"holdout", import.holdout},
        {"max_views", import.maxViews},
        {"dense", import.useDense},
        {"superpixels",
         {{"algorithm", slic[static_cast<int>(superpixels.algorithm)]},
          {"region_size", superpixels.regionSize},
          {"ruler", superpixels.ruler},
          {"iterations", superpixels.iterations}}},
        {"depth_samples", {{"max_reprojection_px", depthSamples.maxReprojectionErrorPx},
                           {"min_views", depthSamples.minViews},
                           {"min_weak_samples", depthSamples.minWeakSamples},
                           {"min_well_seen_share", depthSamples.minWellSeenShare}}},
        {"synthesis",
         {{"target_fraction", synthesis.targetFraction},
          {"candidates", synthesis.candidateCount},
          {"sources", synthesis.sourceCount},
          {"max_inverse_depth_ratio", synthesis.maxInverseDepthRatio},
          {"sky", synthesis.skyEnabled}}},
        {"geometry",
         {{"ransac_threshold", geometry.ransac.inlierThreshold},
          {"ransac_min_points", geometry.ransac.minPoints},
          {"ransac_min_inliers", geometry.ransac.minInliers},
          {"max_grazing_deg", geometry.maxGrazingAngleDegrees},
          {"warp_cell", geometry.warpCellSize},
          {"warp_similarity_weight", geometry.warp.similarityWeight},
          {"mesh", geometry.meshEnabled},
          {"mesh_cell", geometry.depthMesh.cellSize},
          {"mesh_min_samples", geometry.depthMesh.minSamples}}},
        {"selection",
         {{"sigma_geom", selection.likelihood.sigmaGeom},
          {"sigma_photo", selection.likelihood.sigmaPhoto},
          {"sigma_photo_planar", selection.likelihood.sigmaPhotoPlanar},
          {"prior", selection.likelihood.prior},
          {"neighbours", selection.neighbours}}},
    };
}

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The superpixel size for the capture (bake/SuperpixelScale.h), from every view's size and
// its well-seen dense observations (densify's points seen by minViews views or more, the
// depth samples keep), read one view at a time. Structure-from-motion tracks do not count:
// they sit on corners and texture, so how many there are says little about whether every
// small superpixel would hold samples (on the synthetic street's sparse tracks, superpixels
// sized by them lose to the reference size).
Result<SuperpixelScaleSurvey> surveySuperpixelScale(const Capture& capture, const DepthSampleOptions& samples) {
    SuperpixelScaleSurvey survey;
    for (const InputView& view : capture.views) {
        TESSERA_TRY(const std::vector<PointObservation> observations, loadObservations(view));
        const auto wellSeen = std::count_if(observations.begin(), observations.end(), [&](const PointObservation& o) {
            return o.views > 0 && o.views >= samples.minViews;
        });
        survey.addView(view.camera.width(), view.camera.height(), static_cast<uint64_t>(wellSeen));
    }
    return survey;
}

// The views' data in memory while the bake walks its schedule: computed when a step needs
// them, dropped when no later step does, and over the budget the ones needed last first.
class ResidentViews {
public:
    ResidentViews(const Capture& capture, const ViewWorkOptions& options, const BakeSchedule& schedule,
                  uint64_t budget)
        : m_capture(capture), m_options(options), m_schedule(schedule), m_budget(budget),
          m_states(capture.views.size()) {}

    // Makes every view steps [first, end) need resident: drops, while the missing ones would
    // not fit, resident views those steps do not need (needed last first), then computes the
    // missing ones in parallel.
    Status ensure(size_t first, size_t end, uint64_t otherBytes) {
        std::vector<size_t> missing;
        std::vector<char> inBatch(m_states.size(), 0);
        for (size_t step = first; step < end; ++step)
            for (size_t v : m_schedule.needsOf(step)) {
                if (!inBatch[v] && !m_states[v]) missing.push_back(v);
                inBatch[v] = 1;
            }
        std::sort(missing.begin(), missing.end());
        while (m_bytes + otherBytes + missing.size() * perViewBytes() > m_budget) {
            // The resident view outside the batch whose next use is farthest away.
            std::optional<size_t> victim;
            size_t farthest = 0;
            for (size_t v = 0; v < m_states.size(); ++v) {
                if (!m_states[v] || inBatch[v]) continue;
                const size_t next = m_schedule.nextUse(v, first);
                if (!victim || next > farthest) victim = v, farthest = next;
            }
            if (!victim) break;  // the batch alone is over the budget: said in the report
            drop(*victim);
            ++m_evicted;
        }
        std::vector<std::optional<Result<ViewState>>> computed(missing.size());
        std::vector<ViewStageTimes> times(missing.size());
        tbb::parallel_for(size_t{0}, missing.size(), [&](size_t k) {
            computed[k].emplace(computeViewState(m_capture.views[missing[k]], m_options, times[k]));
        });
        for (size_t k = 0; k < missing.size(); ++k) {
            const InputView& view = m_capture.views[missing[k]];
            if (!computed[k]->ok()) return computed[k]->error().withContext(view.name);
            m_times += times[k];
            ViewState& state = m_states[missing[k]].emplace(std::move(*computed[k]).value());
            m_largest = std::max(m_largest, state.bytes);
            if (m_decided[missing[k]]) keepTargetData(state);  // computed again as a target only
            m_bytes += state.bytes;
            if (m_computedOnce[missing[k]]) ++m_recomputed;
            m_computedOnce[missing[k]] = 1;
            ++m_computations;
        }
        return {};
    }

    // After `step` (its view decided and packed): drops the views no later step needs, and
    // of the step's own view what only its own decision and pack read.
    void release(size_t step) {
        const size_t own = m_schedule.viewAt(step);
        m_decided[own] = 1;
        for (size_t v : m_schedule.needsOf(step))
            if (m_states[v] && m_schedule.nextUse(v, step + 1) == m_schedule.steps()) drop(v);
        if (m_states[own]) {
            m_bytes -= m_states[own]->bytes;
            keepTargetData(*m_states[own]);
            m_bytes += m_states[own]->bytes;
        }
    }

    // A step's reads, as selection and pack take them (null where not resident).
    std::vector<SelectionInput> selectionInputs() const {
        std::vector<SelectionInput> inputs;
        for (size_t v = 0; v < m_states.size(); ++v) {
            const auto& s = m_states[v];
            inputs.push_back({&m_capture.views[v], s ? &s->image : nullptr, s ? &s->superpixels : nullptr,
                              s ? &s->geometry : nullptr, s ? &s->pointIds : nullptr});
        }
        return inputs;
    }
    std::vector<const cv::Mat*> depthMaps() const {
        std::vector<const cv::Mat*> maps;
        for (const auto& s : m_states) maps.push_back(s ? &s->depthMap : nullptr);
        return maps;
    }
    const ViewState& state(size_t v) const { return *m_states[v]; }
    bool has(size_t v) const { return m_states[v].has_value(); }
    size_t viewCount() const { return m_states.size(); }

    uint64_t bytes() const { return m_bytes; }
    uint64_t largestView() const { return m_largest; }
    // Before any view is computed, a guess from the image size.
    uint64_t perViewBytes() const {
        if (m_largest > 0) return m_largest;
        const auto& c = m_capture.views.front().camera;
        return static_cast<uint64_t>(c.width()) * static_cast<uint64_t>(c.height()) * 200;
    }
    const ViewStageTimes& times() const { return m_times; }
    size_t computations() const { return m_computations; }
    size_t recomputed() const { return m_recomputed; }
    size_t evicted() const { return m_evicted; }

private:
    void drop(size_t v) {
        m_bytes -= m_states[v]->bytes;
        m_states[v].reset();
    }

    const Capture& m_capture;
    const ViewWorkOptions& m_options;
    const BakeSchedule& m_schedule;
    uint64_t m_budget;
    std::vector<std::optional<ViewState>> m_states;
    std::vector<char> m_computedOnce = std::vector<char>(m_states.size(), 0);
    std::vector<char> m_decided = std::vector<char>(m_states.size(), 0);  // decided and packed
    uint64_t m_bytes = 0, m_largest = 0;
    ViewStageTimes m_times;
    size_t m_computations = 0, m_recomputed = 0, m_evicted = 0;
};

uint64_t peakRssBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<uint64_t>(usage.ru_maxrss) * 1024;
}

// The views baked here (own: all, or the shard's, by index) and the order they are decided
// in: spatially coherent, so that the views a decision reads are mostly those the previous
// decisions read.
struct BakeOrder {
    std::vector<size_t> order;
    std::vector<size_t> own;
};

Result<BakeOrder> bakeOrder(const fs::path& capturePath, std::span<const Eigen::Vector3d> centres,
                            const std::optional<ShardSpec>& shard) {
    const size_t n = centres.size();
    BakeOrder out;
    out.order = spatialOrder(centres);
    out.own = out.order;
    std::sort(out.own.begin(), out.own.end());
    if (shard) {
        if (shard->count > n)
            return makeError("{}: --shard {}/{}: the capture has only {} views to bake, fewer than {} shards",
                             capturePath.string(), shard->index, shard->count, n, shard->count);
        out.own = spatialPartition(centres, shard->count)[shard->index];
        std::vector<char> mine(n, 0);
        for (size_t v : out.own) mine[v] = 1;
        std::erase_if(out.order, [&](size_t v) { return !mine[v]; });
    }
    return out;
}

// A shard package's "shard" record (none for an unsharded bake).
Result<std::optional<nlohmann::json>> shardRecordOf(const Capture& capture, const BakeOptions& options,
                                                    const std::optional<ShardSpec>& shard,
                                                    const std::vector<size_t>& own) {
    if (!shard) return std::optional<nlohmann::json>();
    ShardRecord record;
    record.spec = *shard;
    record.viewCount = capture.views.size();
    record.views.assign(own.begin(), own.end());
    TESSERA_TRY(uint64_t fingerprint, captureFingerprint(capture));
    record.captureFingerprint = hex64(fingerprint);
    record.optionsHash = hex64(hash64(options.toJson().dump()));
    return std::optional<nlohmann::json>(record.toJson());
}

// The end of the batch that starts at step `first`: following steps while what they add to
// compute stays small (at most batchViews views) and within the memory budget.
size_t batchEnd(size_t first, const BakeSchedule& schedule, const ResidentViews& resident, size_t batchViews,
                uint64_t memoryBudget) {
    size_t end = first + 1;
    std::vector<char> counted(resident.viewCount(), 0);
    size_t adds = 0;
    auto add = [&](size_t step, bool commit) {
        size_t extra = 0;
        for (size_t v : schedule.needsOf(step))
            if (!counted[v] && !resident.has(v)) ++extra;
        if (commit)
            for (size_t v : schedule.needsOf(step)) counted[v] = 1;
        return extra;
    };
    adds = add(first, true);
    while (end < schedule.steps() && adds + add(end, false) <= batchViews &&
           resident.bytes() + (adds + add(end, false)) * resident.perViewBytes() <= memoryBudget) {
        adds += add(end, true);
        ++end;
    }
    return end;
}

// Steps [first, end) encoded in parallel (each step's result or error, in step order).
std::vector<std::optional<Result<EncodedView>>> encodeBatch(size_t first, size_t end, const BakeSchedule& schedule,
                                                            const ResidentViews& resident, const Capture& capture,
                                                            const std::vector<ViewSelection>& selections,
                                                            bool sharded) {
    std::vector<std::optional<Result<EncodedView>>> encoded(end - first);
    tbb::parallel_for(first, end, [&](size_t step) {
        const size_t v = schedule.viewAt(step);
        const ViewState& s = resident.state(v);
        const PackInput input{&capture.views[v], &s.image, &s.superpixels, &s.geometry, &selections[step - first]};
        encoded[step - first].emplace(PackStream::encode(input, sharded));
    });
    return encoded;
}

// What the report keeps of one decided view: its label counts, name, synthesis counts and,
// with ground truth, its confusion against the true classes.
Status reportView(BakeReport& report, size_t slot, const fs::path& capturePath, const InputView& view,
                  const ViewState& state, const ViewSelection& selection, const EncodedView& encoded) {
    report.labelCounts[slot] = encoded.labelCounts;
    report.viewNames[slot] = view.name;
    report.synthesis[slot] = state.synthesis;
    if (!report.confusion) return {};
    std::vector<bool> syntheticOnly;
    for (const auto& g : state.geometry.superpixels) syntheticOnly.push_back(g.syntheticDepth);
    const ConfusionInput in{view.name, &state.superpixels, &selection, &syntheticOnly};
    TESSERA_TRY(LabelConfusion one, labelConfusion(capturePath, std::span(&in, 1)));
    report.confusion->add(one);
    return {};
}

// The stage times and the counts of the finished bake.
void finishReport(BakeReport& report, const Capture& capture, const std::vector<size_t>& own,
                  const ResidentViews& resident, const PackStream& pack, double importSeconds,
                  double selectionSeconds, double packSeconds) {
    const ViewStageTimes& times = resident.times();
    report.stages = {{"import", importSeconds + times.image},
                     {"superpixels", times.superpixels},
                     {"depth samples", times.samples},
                     {"depth synthesis", times.synthesis},
                     {"geometry", times.geometry},
                     {"selection", selectionSeconds},
                     {"pack", packSeconds}};
    report.views = own.size();
    report.computations = resident.computations();
    report.recomputed = resident.recomputed();
    report.spilledBytes = pack.spilledBytes();
    report.largestViewBytes = resident.largestView();
    report.peakRssBytes = peakRssBytes();
    report.heldOut = capture.heldOut.size();
    report.points = capture.pointCount;
    for (size_t v : own)
        report.megapixels += capture.views[v].camera.width() * static_cast<double>(capture.views[v].camera.height()) / 1e6;
}

}  // namespace

Result<BakeReport> bakeCapture(const fs::path& capturePath, const fs::path& outPath,
                               const BakeOptions& requested, const BakeRun& run) {
    const auto start = std::chrono::steady_clock::now();
    BakeOptions options = requested;  // with the superpixel size resolved, as the package records it
    const std::optional<ShardSpec>& shard = run.shard;
    BakeReport report;
    report.shard = shard;
    report.memoryBudget = run.memoryBudget ? run.memoryBudget : defaultMemoryBudget();

    auto t0 = std::chrono::steady_clock::now();
    ImportOptions import = options.import;
    import.minImageSide = std::max(import.minImageSide, options.superpixels.regionSize
                                                            ? options.superpixels.regionSize
                                                            : SuperpixelScaleOptions{}.referenceSize);
    import.loadImages = false;  // each view's image is loaded when the view is computed
    import.loadObservations = false;  // and its observations, from the import's temporary file
    TESSERA_TRY(Capture capture, importCapture(capturePath, import));
    const size_t n = capture.views.size();
    std::vector<Eigen::Vector3d> centres;
    for (const auto& v : capture.views) centres.push_back(v.camera.centre());

    TESSERA_TRY(const BakeOrder baked, bakeOrder(capturePath, centres, shard));
    const std::vector<size_t>& own = baked.own;
    std::vector<SelectionInput> cameras;  // what the selector reads of every view
    for (const auto& v : capture.views) cameras.push_back({&v, nullptr, nullptr, nullptr});
    TESSERA_TRY(LabelSelector selector, LabelSelector::create(cameras, options.selection));
    const BakeSchedule schedule(baked.order, selector.neighbours(), n);
    const std::vector<size_t> needed = schedule.neededViews();
    // Every photo, also those a shard does not bake: the exposures are the whole capture's,
    // the same in every shard (merged packages are the unsharded bake's bytes). It decodes
    // each photo before any long work, so that a truncated one is found first.
    TESSERA_TRY(capture.exposure, estimateExposure(capture));
    if (!options.superpixels.regionSize) {
        TESSERA_TRY(const SuperpixelScaleSurvey survey, surveySuperpixelScale(capture, options.depthSamples));
        options.superpixels.regionSize = survey.chosenSize();
        report.superpixelScale = survey.describe();
        logInfo("superpixel size: {}", report.superpixelScale);
    }
    report.superpixelSize = options.superpixels.regionSize;
    const double importSeconds = secondsSince(t0);
    std::vector<size_t> slotOf(n, 0);  // a view's index in the package
    for (size_t k = 0; k < own.size(); ++k) slotOf[own[k]] = k;

    TESSERA_TRY(const std::optional<nlohmann::json> shardRecord, shardRecordOf(capture, options, shard, own));
    TESSERA_TRY(PackStream pack, PackStream::create(outPath, capture, options.toJson(), own.size(), shardRecord,
                                                        run.maxPendingBytes));

    const ViewWorkOptions work{options.superpixels, options.depthSamples, options.synthesis, options.geometry};
    ResidentViews resident(capture, work, schedule, report.memoryBudget);
    const bool groundTruth = capture.hasGroundTruth && fs::is_directory(capturePath / "gt" / "classes");
    if (groundTruth) report.confusion.emplace();
    report.labelCounts.resize(own.size());
    report.viewNames.resize(own.size());
    report.synthesis.resize(own.size());
    // Views computed together (in parallel) before the steps that need them are decided.
    const size_t batchViews = std::max<size_t>(2, 2 * static_cast<size_t>(tbb::this_task_arena::max_concurrency()));
    double selectionSeconds = 0, packSeconds = 0;
    uint64_t peakResident = 0;
    Progress progress("bake", schedule.steps(), "views");
    for (size_t first = 0; first < schedule.steps();) {
        const size_t end = batchEnd(first, schedule, resident, batchViews, report.memoryBudget);
        TESSERA_CHECK(resident.ensure(first, end, pack.pendingBytes()));
        peakResident = std::max(peakResident, resident.bytes() + pack.pendingBytes());

        // Decide the batch's views in order (each parallel over its superpixels), encode
        // them in parallel, hand them to the package in order.
        t0 = std::chrono::steady_clock::now();
        const auto inputs = resident.selectionInputs();
        const auto depthMaps = resident.depthMaps();
        std::vector<ViewSelection> selections(end - first);
        for (size_t step = first; step < end; ++step)
            selections[step - first] = selector.select(schedule.viewAt(step), inputs, depthMaps);
        selectionSeconds += secondsSince(t0);

        t0 = std::chrono::steady_clock::now();
        auto encoded = encodeBatch(first, end, schedule, resident, capture, selections, shard.has_value());
        for (size_t step = first; step < end; ++step) {
            const size_t v = schedule.viewAt(step);
            auto& e = *encoded[step - first];
            if (!e.ok()) return e.error().withContext(fmt::format("{} (pack)", capture.views[v].name));
            TESSERA_CHECK(reportView(report, slotOf[v], capturePath, capture.views[v], resident.state(v),
                                     selections[step - first], *e));
            TESSERA_CHECK(pack.add(slotOf[v], std::move(e).value()));
            peakResident = std::max(peakResident, resident.bytes() + pack.pendingBytes());
            resident.release(step);
            progress.advance();
        }
        packSeconds += secondsSince(t0);
        first = end;
    }
    t0 = std::chrono::steady_clock::now();
    TESSERA_TRY(report.packageBytes, pack.finish());
    packSeconds += secondsSince(t0);

    finishReport(report, capture, own, resident, pack, importSeconds, selectionSeconds, packSeconds);
    report.computed = needed.size();
    report.peakResidentBytes = peakResident;
    report.totalSeconds = secondsSince(start);
    return report;
}

std::string formatLabelTable(const std::vector<std::array<uint32_t, kLabelCount>>& counts) {
    std::vector<std::array<uint64_t, kLabelCount>> wide;
    for (const auto& c : counts) wide.push_back({c[0], c[1], c[2], c[3]});
    return formatLabelTable(computeLabelTable(wide));
}

std::string formatSynthesisCounts(const BakeReport& report) {
    SynthesisCounts all;
    for (const SynthesisCounts& c : report.synthesis) all += c;
    const auto percent = [](uint64_t part, uint64_t whole) { return 100.0 * double(part) / double(std::max<uint64_t>(whole, 1)); };
    return fmt::format(
        "depth synthesis: {} of {} superpixels ({:.1f} %) have no real depth sample; {} got depth from "
        "similar superpixels, {} the sky's, and {} none ({} with no similar superpixel within reach, {} "
        "whose similar superpixels disagree): {:.1f} % of all are not drawn",
        all.targets, all.superpixels, percent(all.targets, all.superpixels), all.synthesised, all.sky,
        all.noSources + all.inconsistent, all.noSources, all.inconsistent,
        percent(all.noSources + all.inconsistent, all.superpixels));
}

std::string formatStageTimes(const BakeReport& report) {
    std::string out;
    for (const auto& s : report.stages) out += fmt::format("  {:<16} {:8.2f} s\n", s.stage, s.seconds);
    out += fmt::format("  {:<16} {:8.2f} s  ({:.2f} s per megapixel, {:.2f} MP in {} views)\n", "total",
                       report.totalSeconds, report.totalSeconds / std::max(1e-9, report.megapixels),
                       report.megapixels, report.views);
    out += fmt::format("  (stage times are summed over views; views are computed in parallel)\n");
    out += fmt::format("  memory: budget {:.1f} MB; view data resident at most {:.1f} MB (largest view {:.1f} MB), "
                       "peak RSS {:.1f} MB; {} view computations for {} views ({} again after eviction){}{}\n",
                       report.memoryBudget / 1e6, report.peakResidentBytes / 1e6, report.largestViewBytes / 1e6,
                       report.peakRssBytes / 1e6, report.computations, report.computed, report.recomputed,
                       report.spilledBytes ? fmt::format("; {:.1f} MB of decided views waited for the package on disk",
                                                         report.spilledBytes / 1e6)
                                           : std::string(),
                       report.peakResidentBytes > report.memoryBudget
                           ? " -- over the budget: the views one decision reads did not fit in it"
                           : "");
    return out;
}

}  // namespace tessera::baker

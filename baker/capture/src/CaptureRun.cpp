#include "capture/CaptureRun.h"

#include <chrono>
#include <memory>
#include <set>

#include "PhotoSet.h"
#include "Subprocess.h"
#include "capture/ColmapStages.h"
#include "colmap/ColmapModel.h"
#include "colmap/ModelStats.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::capture {

namespace fs = std::filesystem;

namespace {

// Runs one COLMAP stage with a progress bar fed from its log lines.
Status runStage(const std::string& label, const std::vector<std::string>& args, uint64_t total,
                const fs::path& log) {
    Progress progress(label, total, "");
    uint64_t shown = 0;
    TESSERA_TRY(ProcessResult r, runProcess(args, {"QT_QPA_PLATFORM=offscreen"}, log,
                                            [&](const std::string& line) {
                                                auto p = parseProgressLine(line);
                                                if (!p || p->done <= shown) return;
                                                const uint64_t done = std::min<uint64_t>(p->done, total);
                                                if (done > shown) progress.advance(done - shown);
                                                shown = std::max<uint64_t>(shown, done);
                                            }));
    progress.finish();
    if (r.exitCode != 0)
        return makeError("COLMAP {} failed (exit status {}); see {}. Last lines:\n{}", args[1],
                         r.exitCode, log.string(), r.tail);
    return {};
}

// The largest of the models the mapper made in `sparse`; the summary gets the model count
// and the photos it registered. Fewer than all photos registered is an error unless
// options.allowPartial.
Result<std::unique_ptr<colmap::Model>> largestModel(const fs::path& sparse, const std::vector<Photo>& photos,
                                                    const CaptureOptions& options, CaptureSummary& summary) {
    const uint64_t n = photos.size();
    std::unique_ptr<colmap::Model> best;
    for (const auto& entry : fs::directory_iterator(sparse)) {
        if (!entry.is_directory()) continue;
        TESSERA_TRY(colmap::Model m, colmap::readBinaryModel(entry.path()));
        ++summary.models;
        if (!best || m.images.size() > best->images.size())
            best = std::make_unique<colmap::Model>(std::move(m));
    }
    if (!best || best->images.empty())
        return makeError("{}: reconstruction failed: COLMAP's mapper registered no images "
                         "(too little overlap or texture?); see {}",
                         options.photos.string(), summary.log.string());
    std::set<std::string> registered;
    for (const auto& [id, image] : best->images) registered.insert(image.name);
    for (const Photo& p : photos)
        if (!registered.count(p.name)) summary.unregistered.push_back(p.name);
    summary.registered = registered.size();
    if (!summary.unregistered.empty()) {
        std::string names;
        for (const auto& name : summary.unregistered) names += (names.empty() ? "" : ", ") + name;
        if (!options.allowPartial)
            return makeError("{}: COLMAP registered only {} of {} photos ({} models); not "
                             "registered: {}. Rerun with --allow-partial to continue with the "
                             "largest model",
                             options.photos.string(), summary.registered, n, summary.models, names);
        logInfo("capture: warning: continuing with {} of {} photos; not registered: {}",
                summary.registered, n, names);
    }
    return best;
}

}  // namespace

Result<CaptureSummary> runCapture(const CaptureOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    if (findProgram("colmap").empty())
        return makeError(
            "COLMAP is not installed (no 'colmap' in PATH): run scripts/setup, or "
            "'sudo apt-get install colmap' on Debian/Ubuntu");
    TESSERA_TRY(const auto videos, listVideos(options.photos));
    if (options.matcher != "auto" && !matcherFromName(options.matcher))
        return makeError("--matcher '{}': expected auto, exhaustive, sequential or spatial",
                         options.matcher);
    if (!options.vocabTree.empty() && !fs::is_regular_file(options.vocabTree))
        return makeError("--vocab-tree {}: no such file (a COLMAP vocabulary tree, .bin)",
                         options.vocabTree.string());
    // Photos are listed and counted before anything of an earlier capture is removed.
    std::vector<fs::path> sources;
    if (videos.empty()) {
        TESSERA_TRY(sources, listPhotos(options.photos));
        if (sources.size() < static_cast<size_t>(options.minImages))
            return makeError("{}: too few images: {} (JPEG, PNG or TIFF); need at least {}",
                             options.photos.string(), sources.size(), options.minImages);
    } else if (fs::is_directory(options.photos)) {
        TESSERA_TRY(const auto photosToo, listPhotos(options.photos));
        if (!photosToo.empty())
            return makeError("{}: holds both photos and videos; give one kind per capture",
                             options.photos.string());
    }
    // Video frames come in order along the camera's path: sequential matching is linear in
    // their number where exhaustive matching is quadratic.
    const Matcher matcher = options.matcher != "auto" ? *matcherFromName(options.matcher)
                            : videos.empty()          ? defaultMatcher(sources.size())
                                                      : Matcher::Sequential;
    if (!options.vocabTree.empty() && matcher != Matcher::Sequential)
        return makeError("--vocab-tree closes loops in sequential matching; use --matcher sequential");

    const fs::path work = options.out / "colmap";
    std::error_code ec;
    fs::remove_all(work, ec);  // a fresh database: COLMAP would append to an old one
    fs::remove_all(options.out / "sparse", ec);
    fs::create_directories(work / "sparse", ec);
    if (ec) return makeError("{}: cannot create folder: {}", work.string(), ec.message());
    CaptureSummary summary;
    summary.log = work / "colmap.log";
    summary.videos = videos.size();
    if (!videos.empty()) {
        // The sharpest frames of the videos, extracted under colmap/frames/.
        TESSERA_TRY(sources, extractSharpFrames(videos, work / "frames", options.video, summary.log));
        if (sources.size() < static_cast<size_t>(options.minImages))
            return makeError("{}: too few frames kept from the video{}: {}; need at least {} "
                             "(raise --frame-rate)",
                             options.photos.string(), videos.size() > 1 ? "s" : "", sources.size(),
                             options.minImages);
    }
    summary.photos = sources.size();
    TESSERA_TRY(auto photos, preparePhotos(sources, options.out / "images", options.maxSize));

    ColmapSettings s;
    s.database = (work / "database.db").string();
    s.images = (options.out / "images").string();
    s.sparseOut = (work / "sparse").string();
    s.threads = options.threads;
    s.maxFeatures = options.maxFeatures;
    s.singleCamera = options.singleCamera;
    s.matcher = matcher;
    s.vocabTree = options.vocabTree.string();
    s.width = photos[0].width;
    s.height = photos[0].height;
    bool sameSize = true;
    for (const Photo& p : photos) sameSize &= p.width == s.width && p.height == s.height;
    if (options.singleCamera && !sameSize)
        return makeError("{}: the photos differ in size; a single camera cannot fit them "
                         "(use --multi-camera)", options.photos.string());
    if (options.singleCamera && photos[0].focalPixels) {
        s.focalPixels = photos[0].focalPixels;
        summary.exifFocal = true;
        logInfo("capture: EXIF focal length {:.1f} px at {}x{} seeds the camera", *s.focalPixels,
                s.width, s.height);
    } else if (options.maxSize > 0 && !options.singleCamera) {
        logInfo("capture: note: downscaled copies carry no EXIF; COLMAP guesses each focal length");
    }

    const uint64_t n = photos.size();
    const uint64_t blocks = (n + 49) / 50;
    TESSERA_CHECK(runStage("capture: features (COLMAP)", featureExtractorArgs(s), n, summary.log));
    TESSERA_CHECK(runStage("capture: matching (COLMAP)", matcherArgs(s),
                           matcher == Matcher::Exhaustive ? blocks * blocks : n, summary.log));
    TESSERA_CHECK(runStage("capture: mapping (COLMAP)", mapperArgs(s), n, summary.log));

    TESSERA_TRY(const std::unique_ptr<colmap::Model> best, largestModel(work / "sparse", photos, options, summary));
    const colmap::ModelStats stats = colmap::computeModelStats(*best);
    summary.points = stats.points;
    summary.meanReprojectionError = stats.meanReprojectionError;
    summary.medianReprojectionError = stats.medianReprojectionError;
    TESSERA_CHECK(colmap::writeTextModel(*best, options.out / "sparse"));
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
}

}  // namespace tessera::capture

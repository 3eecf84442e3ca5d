#include "capture/VideoFrames.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>

#include "Subprocess.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::capture {
namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// The video's length in seconds (ffprobe), for the progress bar; nothing when unknown.
std::optional<double> durationOf(const fs::path& video, const fs::path& log) {
    double seconds = -1;
    auto r = runProcess({"ffprobe", "-v", "error", "-show_entries", "format=duration", "-of",
                         "default=noprint_wrappers=1:nokey=1", video.string()},
                        {}, log, [&](const std::string& line) {
                            double value = 0;
                            auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), value);
                            if (ec == std::errc() && value > 0) seconds = value;
                        });
    if (!r || r->exitCode != 0 || seconds <= 0) return std::nullopt;
    return seconds;
}

// The frames ffmpeg wrote for one video, sorted (their names are zero-padded numbers).
std::vector<fs::path> framesIn(const fs::path& dir) {
    std::vector<fs::path> frames;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file() && entry.path().extension() == ".jpg") frames.push_back(entry.path());
    std::sort(frames.begin(), frames.end());
    return frames;
}

}  // namespace

bool isVideoFile(const fs::path& path) {
    static const char* const kExtensions[] = {".mp4", ".mov", ".m4v", ".mkv", ".avi", ".webm", ".mts", ".m2ts"};
    const std::string ext = lowerExtension(path);
    return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

Result<std::vector<fs::path>> listVideos(const fs::path& input) {
    std::error_code ec;
    if (fs::is_regular_file(input, ec)) {
        if (!isVideoFile(input))
            return makeError("{}: not a video (.mp4, .mov, .m4v, .mkv, .avi, .webm, .mts) nor a "
                             "folder of photos",
                             input.string());
        return std::vector<fs::path>{input};
    }
    std::vector<fs::path> videos;
    if (!fs::is_directory(input, ec)) return makeError("{}: no such file or folder", input.string());
    for (const auto& entry : fs::directory_iterator(input, ec))
        if (entry.is_regular_file() && isVideoFile(entry.path())) videos.push_back(entry.path());
    std::sort(videos.begin(), videos.end());
    return videos;
}

Result<double> sharpness(const fs::path& image) {
    const cv::Mat grey = cv::imread(image.string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) return makeError("{}: cannot read the extracted frame", image.string());
    cv::Mat laplacian;
    cv::Laplacian(grey, laplacian, CV_32F);
    cv::Scalar mean, deviation;
    cv::meanStdDev(laplacian, mean, deviation);
    return deviation[0] * deviation[0];
}

std::vector<size_t> sharpestOfEach(const std::vector<double>& scores, int sharpestOf) {
    std::vector<size_t> kept;
    const size_t window = static_cast<size_t>(std::max(1, sharpestOf));
    for (size_t start = 0; start < scores.size(); start += window) {
        const size_t end = std::min(scores.size(), start + window);
        kept.push_back(static_cast<size_t>(
            std::max_element(scores.begin() + std::ptrdiff_t(start), scores.begin() + std::ptrdiff_t(end)) -
            scores.begin()));
    }
    return kept;
}

Result<std::vector<fs::path>> extractSharpFrames(const std::vector<fs::path>& videos,
                                                 const fs::path& workDir,
                                                 const VideoOptions& options,
                                                 const fs::path& log) {
    if (!(options.frameRate > 0 && options.frameRate <= 120))
        return makeError("--frame-rate must be in (0, 120] frames per second");
    if (options.sharpestOf < 1 || options.sharpestOf > 30)
        return makeError("--sharpest-of must be between 1 and 30");
    if (findProgram("ffmpeg").empty() || findProgram("ffprobe").empty())
        return makeError("video input needs ffmpeg and ffprobe, which are not installed: run "
                         "scripts/setup, or 'sudo apt-get install ffmpeg'");
    const double extractRate = options.frameRate * options.sharpestOf;
    // Frames are named after their video: two videos with one name would collide in images/.
    for (size_t a = 0; a < videos.size(); ++a)
        for (size_t b = a + 1; b < videos.size(); ++b)
            if (videos[a].stem() == videos[b].stem())
                return makeError("{} and {}: two videos with the same name; rename one",
                                 videos[a].string(), videos[b].string());
    std::vector<fs::path> kept;
    for (size_t v = 0; v < videos.size(); ++v) {
        const fs::path& video = videos[v];
        // One folder per video, so that same-named frames of two videos cannot collide.
        const fs::path dir = workDir / fmt::format("{:03d}_{}", v, video.stem().string());
        std::error_code ec;
        fs::remove_all(dir, ec);
        fs::create_directories(dir, ec);
        if (ec) return makeError("{}: cannot create folder: {}", dir.string(), ec.message());

        const std::optional<double> seconds = durationOf(video, log);
        const uint64_t expected = seconds ? uint64_t(*seconds * extractRate) + 1 : 0;
        Progress progress(fmt::format("capture: frames of {}", video.filename().string()), expected,
                          "frames");
        uint64_t shown = 0;
        // -progress prints "frame=N" lines as it goes; the frames are high-quality JPEGs.
        TESSERA_TRY(ProcessResult r,
                    runProcess({"ffmpeg", "-hide_banner", "-nostdin", "-loglevel", "error", "-nostats",
                                "-progress", "pipe:1", "-i", video.string(), "-vf",
                                fmt::format("fps={}", extractRate), "-q:v", "2",
                                (dir / (video.stem().string() + "_%06d.jpg")).string()},
                               {}, log, [&](const std::string& line) {
                                   uint64_t frame = 0;
                                   if (line.rfind("frame=", 0) != 0) return;
                                   std::from_chars(line.data() + 6, line.data() + line.size(), frame);
                                   frame = std::min(frame, expected);  // the estimate may be short
                                   if (frame > shown) progress.advance(frame - shown);
                                   shown = std::max(shown, frame);
                               }));
        progress.finish();
        if (r.exitCode != 0)
            return makeError("{}: ffmpeg cannot read this video (exit status {}): {}", video.string(),
                             r.exitCode, r.tail);
        const std::vector<fs::path> frames = framesIn(dir);
        if (frames.empty()) return makeError("{}: the video has no frames", video.string());

        std::vector<std::optional<Result<double>>> scores(frames.size());
        tbb::parallel_for(size_t{0}, frames.size(), [&](size_t i) { scores[i].emplace(sharpness(frames[i])); });
        std::vector<double> values;
        for (auto& score : scores) {
            if (!score->ok()) return score->error();
            values.push_back(score->value());
        }
        const std::vector<size_t> chosen = sharpestOfEach(values, options.sharpestOf);
        for (size_t i : chosen) kept.push_back(frames[i]);
        logInfo("capture: {}: kept {} of {} frames ({:g} per second, the sharpest of each {})",
                video.filename().string(), chosen.size(), frames.size(), options.frameRate,
                options.sharpestOf);
    }
    return kept;
}

}  // namespace tessera::capture

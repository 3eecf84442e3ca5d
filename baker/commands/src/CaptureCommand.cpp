#include <fmt/format.h>

#include <memory>
#include <string>

#include "capture/CaptureRun.h"
#include "commands/CommandRegistry.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"

namespace tessera::baker {

Command registerCaptureCommand(CLI::App& root) {
    auto o = std::make_shared<capture::CaptureOptions>();
    auto multiCamera = std::make_shared<bool>(false);
    CLI::App* app = root.add_subcommand(
        "capture",
        "Calibrate a folder of photos, a video or a folder of videos with COLMAP (CPU) into a "
        "capture (images/, sparse/)");
    app->add_option("photos", o->photos,
                    "Folder of photos (JPEG, PNG or TIFF), a video (.mp4, .mov, .mkv, ...) or a "
                    "folder of videos")
        ->required();
    app->add_option("--out", o->out, "Capture folder to write")->required();
    app->add_option("--max-size", o->maxSize,
                    "Downscale the photos first so the long side is at most this (0: keep)")
        ->capture_default_str();
    app->add_option("--matcher", o->matcher,
                    "auto (exhaustive up to 60 photos, else sequential; sequential for video), "
                    "exhaustive, sequential (photos in order of capture) or spatial (GPS in EXIF)")
        ->capture_default_str();
    auto* video = "Video";
    app->add_option("--frame-rate", o->video.frameRate, "Frames kept per second of video")
        ->capture_default_str()->group(video);
    app->add_option("--sharpest-of", o->video.sharpestOf,
                    "Each kept frame is the sharpest (variance of the Laplacian) of this many "
                    "consecutive candidates")
        ->capture_default_str()->group(video);
    app->add_option("--vocab-tree", o->vocabTree,
                    "COLMAP vocabulary tree (.bin): sequential matching also closes loops "
                    "(places the video revisits)")
        ->group(video);
    app->add_option("--threads", o->threads, "Threads COLMAP uses")->capture_default_str();
    app->add_option("--max-features", o->maxFeatures, "SIFT features per photo (fewer: faster)")
        ->capture_default_str();
    app->add_flag("--multi-camera", *multiCamera,
                  "Photos from different cameras or zoom settings (one camera each)");
    app->add_flag("--allow-partial", o->allowPartial,
                  "Continue with the largest model when some photos do not register");
    return Command{app, [o, multiCamera]() -> Status {
                       TESSERA_CHECK(checkOutputDirectory(o->out, "--out"));
                       if (o->maxSize < 0) return makeError("--max-size must be >= 0");
                       if (o->threads < 1) return makeError("--threads must be >= 1");
                       if (o->maxFeatures < 100) return makeError("--max-features must be >= 100");
                       o->singleCamera = !*multiCamera;
                       TESSERA_TRY(capture::CaptureSummary s, capture::runCapture(*o));
                       if (s.videos > 0)
                           logInfo("capture: {} frame(s) kept from {} video(s)", s.photos, s.videos);
                       logInfo(
                           "capture: wrote {}: {} of {} photos registered ({} model{}), {} points, "
                           "reprojection error mean {:.3f} px, median {:.3f} px, {:.1f} s; COLMAP "
                           "log {}",
                           o->out.string(), s.registered, s.photos, s.models,
                           s.models == 1 ? "" : "s", s.points, s.meanReprojectionError,
                           s.medianReprojectionError, s.seconds, s.log.string());
                       return {};
                   }};
}

}  // namespace tessera::baker

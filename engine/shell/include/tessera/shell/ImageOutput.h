#pragma once
// Frames out of tessera-view and tessera-edit: PNG files (written atomically) and an MP4
// through ffmpeg.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "tessera/core/FileIO.h"
#include "tessera/core/Result.h"

namespace tessera::shell {

// Tightly packed RGBA8 rows, top to bottom.
Status writePng(const std::filesystem::path& path, int width, int height,
                std::span<const uint8_t> rgba);

// "frame_0042.png"
std::string frameFileName(int index);

// Pipes raw RGBA frames into `ffmpeg ... -c:v libx264 -pix_fmt yuv420p out.mp4`.
class VideoEncoder {
public:
    // Fails with a clear message when ffmpeg is not installed.
    static Result<VideoEncoder> start(const std::filesystem::path& out, int width, int height,
                                      double fps);
    VideoEncoder(VideoEncoder&& other) noexcept;
    VideoEncoder& operator=(VideoEncoder&&) = delete;
    ~VideoEncoder();

    Status addFrame(std::span<const uint8_t> rgba);
    // Closes the pipe and checks ffmpeg's exit status.
    Status finish();

private:
    VideoEncoder() = default;
    std::FILE* m_pipe = nullptr;
    std::filesystem::path m_out;
    // ffmpeg writes the MP4 into this (through /dev/fd/N), so that a failed or killed render
    // leaves no half-written video at the output path.
    std::optional<AtomicFile> m_file;
    size_t m_frameBytes = 0;
};

}  // namespace tessera::shell

#include "tessera/shell/ImageOutput.h"

#include <stb_image_write.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "tessera/core/FileIO.h"

namespace tessera::shell {
namespace {

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::byte>*>(context);
    const auto* bytes = static_cast<const std::byte*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

Status writePng(const std::filesystem::path& path, int width, int height,
                std::span<const uint8_t> rgba) {
    if (width < 1 || height < 1 ||
        rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4)
        return makeError("{}: {} bytes are not a {}x{} RGBA image", path.string(), rgba.size(),
                         width, height);
    std::vector<std::byte> png;
    if (!stbi_write_png_to_func(appendBytes, &png, width, height, 4, rgba.data(), width * 4))
        return makeError("{}: PNG encoding failed", path.string());
    return writeFileAtomic(path, png);
}

std::string frameFileName(int index) { return fmt::format("frame_{:04d}.png", index); }

Result<VideoEncoder> VideoEncoder::start(const std::filesystem::path& out, int width,
                                         int height, double fps) {
    if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0)
        return makeError("{}: --video needs ffmpeg, which is not installed (apt-get install ffmpeg)",
                         out.string());
    VideoEncoder encoder;
    TESSERA_TRY(encoder.m_file, AtomicFile::create(out));
    // ffmpeg inherits a duplicate of the temporary's descriptor (dup() clears close-on-exec)
    // and writes the MP4 through it; the container is named, as the file name has no
    // extension to choose it by.
    const int childFd = ::dup(encoder.m_file->descriptor());
    if (childFd < 0) return makeError("{}: cannot pass the output to ffmpeg", out.string());
    const std::string command = fmt::format(
        "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s {}x{} -r {} -i - "
        "-c:v libx264 -pix_fmt yuv420p -f mp4 file:/dev/fd/{}",
        width, height, fps, childFd);
    encoder.m_pipe = popen(command.c_str(), "w");
    ::close(childFd);
    if (!encoder.m_pipe) return makeError("{}: cannot start ffmpeg", out.string());
    encoder.m_out = out;
    encoder.m_frameBytes = static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
    return encoder;
}

VideoEncoder::VideoEncoder(VideoEncoder&& other) noexcept
    : m_pipe(std::exchange(other.m_pipe, nullptr)),
      m_out(std::move(other.m_out)),
      m_file(std::move(other.m_file)),
      m_frameBytes(other.m_frameBytes) {}

VideoEncoder::~VideoEncoder() {
    if (m_pipe) pclose(m_pipe);
}

Status VideoEncoder::addFrame(std::span<const uint8_t> rgba) {
    if (rgba.size() != m_frameBytes)
        return makeError("{}: frame of {} bytes, expected {}", m_out.string(), rgba.size(), m_frameBytes);
    if (std::fwrite(rgba.data(), 1, rgba.size(), m_pipe) != rgba.size())
        return makeError("{}: ffmpeg stopped accepting frames", m_out.string());
    return {};
}

Status VideoEncoder::finish() {
    if (!m_pipe) return {};
    const int status = pclose(std::exchange(m_pipe, nullptr));
    if (status != 0) return makeError("{}: ffmpeg failed (exit status {})", m_out.string(), status);
    return m_file->commit();
}

}  // namespace tessera::shell

#include "densify/DepthMapFile.h"

#include <cstring>

#include "tessera/core/ByteReader.h"
#include "tessera/core/ByteWriter.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Hash.h"

namespace tessera::densify {
namespace fs = std::filesystem;

namespace {

constexpr char kMagic[4] = {'T', 'D', 'M', 'P'};
constexpr uint32_t kVersion = 1;
constexpr uint32_t kMaxSide = 16384;

void appendPlane(ByteWriter& out, const cv::Mat& plane) {
    for (int y = 0; y < plane.rows; ++y)
        out.append(std::as_bytes(std::span(plane.ptr<float>(y), size_t(plane.cols))));
}

Status readPlane(ByteReader& in, cv::Mat& plane, int width, int height) {
    plane.create(height, width, CV_32FC1);
    for (int y = 0; y < height; ++y) {
        TESSERA_TRY(auto row, in.take(size_t(width) * sizeof(float)));
        std::memcpy(plane.ptr<float>(y), row.data(), row.size());
    }
    return {};
}

}  // namespace

fs::path depthMapPath(const fs::path& capture, uint32_t visIndex) {
    return capture / "dense" / "depth" / ("view-" + std::to_string(visIndex) + ".tdm");
}

Status writeDepthMapFile(const fs::path& path, uint64_t key, const DepthMap& map) {
    if (map.depth.type() != CV_32FC1 || map.score.type() != CV_32FC1 || map.depth.size() != map.score.size())
        return makeError("{}: depth and score maps must be float planes of one size", path.string());
    ByteWriter out;
    out.append(std::as_bytes(std::span(kMagic)));
    out.write(kVersion);
    out.write(key);
    out.write(uint32_t(map.depth.cols));
    out.write(uint32_t(map.depth.rows));
    appendPlane(out, map.depth);
    appendPlane(out, map.score);
    out.write(hash64(out.bytes()));
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) return makeError("{}: cannot create the folder: {}", path.parent_path().string(), ec.message());
    return writeFileAtomic(path, out.bytes());
}

Result<DepthMap> readDepthMapFile(const fs::path& path, uint64_t expectedKey, int expectedWidth,
                                  int expectedHeight) {
    TESSERA_TRY(auto bytes, readFile(path));
    const std::string name = path.string();
    if (bytes.size() < 4 + 4 + 8 + 8 + 8 || std::memcmp(bytes.data(), kMagic, 4) != 0)
        return makeError("{}: not a densify depth map (no TDMP header)", name);
    const size_t body = bytes.size() - sizeof(uint64_t);
    uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + body, sizeof(stored));
    if (hash64(std::span(bytes).first(body)) != stored)
        return makeError("{}: corrupt depth map (checksum mismatch): run that view's shard again", name);
    ByteReader in(std::span<const std::byte>(bytes).first(body), name);
    TESSERA_CHECK(in.skip(4));
    TESSERA_TRY(uint32_t version, in.read<uint32_t>());
    if (version != kVersion) return makeError("{}: depth map version {}, expected {}", name, version, kVersion);
    TESSERA_TRY(uint64_t key, in.read<uint64_t>());
    if (key != expectedKey)
        return makeError("{}: computed from another capture or other options (key {:016x}, expected "
                         "{:016x}): run densify --shard again with the same options",
                         name, key, expectedKey);
    TESSERA_TRY(uint32_t width, in.read<uint32_t>());
    TESSERA_TRY(uint32_t height, in.read<uint32_t>());
    if (width > kMaxSide || height > kMaxSide || int(width) != expectedWidth || int(height) != expectedHeight)
        return makeError("{}: depth map is {}x{}, the view is {}x{}", name, width, height, expectedWidth,
                         expectedHeight);
    if (in.remaining() != size_t(width) * height * 2 * sizeof(float))
        return makeError("{}: {} bytes of maps, expected {}", name, in.remaining(),
                         size_t(width) * height * 2 * sizeof(float));
    DepthMap map;
    TESSERA_CHECK(readPlane(in, map.depth, int(width), int(height)));
    TESSERA_CHECK(readPlane(in, map.score, int(width), int(height)));
    return map;
}

}  // namespace tessera::densify

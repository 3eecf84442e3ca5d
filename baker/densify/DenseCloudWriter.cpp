#include "densify/DenseCloudWriter.h"

#include <fmt/format.h>

#include <algorithm>

#include "tessera/core/ByteWriter.h"
#include "tessera/core/FileIO.h"

namespace tessera::densify {

namespace {

// A rerun that fuses the same points leaves the files, and their times, as they were: the
// sharded chain's later steps tell from those times what is still up to date.
Status writeUnlessSame(const std::filesystem::path& path, std::span<const std::byte> bytes) {
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == bytes.size() && !ec) {
        auto old = readFile(path);
        if (old && std::equal(old->begin(), old->end(), bytes.begin(), bytes.end())) return {};
    }
    return writeFileAtomic(path, bytes);
}

}  // namespace

Status writeDenseCloud(const std::filesystem::path& ply, const std::vector<FusedPoint>& points) {
    ByteWriter vis;
    vis.write<uint64_t>(points.size());
    for (const FusedPoint& p : points) {
        vis.write<uint32_t>(static_cast<uint32_t>(p.visibleIn.size()));
        for (uint32_t index : p.visibleIn) vis.write<uint32_t>(index);
    }
    TESSERA_CHECK(writeUnlessSame(ply.string() + ".vis", vis.bytes()));

    const std::string header = fmt::format(
        "ply\nformat binary_little_endian 1.0\ncomment written by tessera-bake densify\n"
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n",
        points.size());
    ByteWriter body;
    body.append(std::as_bytes(std::span(header.data(), header.size())));
    for (const FusedPoint& p : points) {
        for (int i = 0; i < 3; ++i) body.write<float>(p.position[i]);
        for (uint8_t c : p.rgb) body.write<uint8_t>(c);
    }
    return writeUnlessSame(ply, body.bytes());
}

}  // namespace tessera::densify

#include "densify/DenseCloudWriter.h"

#include <fmt/format.h>

#include "tessera/core/ByteWriter.h"
#include "tessera/core/FileIO.h"

namespace tessera::densify {

Status writeDenseCloud(const std::filesystem::path& ply, const std::vector<FusedPoint>& points) {
    ByteWriter vis;
    vis.write<uint64_t>(points.size());
    for (const FusedPoint& p : points) {
        vis.write<uint32_t>(static_cast<uint32_t>(p.visibleIn.size()));
        for (uint32_t index : p.visibleIn) vis.write<uint32_t>(index);
    }
    TESSERA_CHECK(writeFileAtomic(ply.string() + ".vis", vis.bytes()));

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
    return writeFileAtomic(ply, body.bytes());
}

}  // namespace tessera::densify

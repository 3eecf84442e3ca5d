// COLMAP binary model writer: the exact layout COLMAP's WriteBinary* functions produce
// (little-endian; uint32 camera/image ids, int32 model id, uint64 sizes, counts and point
// ids, null-terminated names).
#include <bit>

#include "colmap/ColmapModel.h"
#include "tessera/core/ByteWriter.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

static_assert(std::endian::native == std::endian::little,
              "the COLMAP binary writer copies values as they lie in memory");

std::vector<std::byte> camerasBytes(const Model& model) {
    ByteWriter out;
    out.write<uint64_t>(model.cameras.size());
    for (const auto& [id, camera] : model.cameras) {
        out.write<uint32_t>(id);
        out.write<int32_t>(static_cast<int32_t>(camera.model));
        out.write<uint64_t>(camera.width);
        out.write<uint64_t>(camera.height);
        for (double param : camera.params) out.write<double>(param);
    }
    return out.take();
}

std::vector<std::byte> imagesBytes(const Model& model) {
    ByteWriter out;
    out.write<uint64_t>(model.images.size());
    for (const auto& [id, image] : model.images) {
        out.write<uint32_t>(id);
        out.write<double>(image.rotation.w());
        out.write<double>(image.rotation.x());
        out.write<double>(image.rotation.y());
        out.write<double>(image.rotation.z());
        for (int i = 0; i < 3; ++i) out.write<double>(image.translation[i]);
        out.write<uint32_t>(image.cameraId);
        out.append(std::as_bytes(std::span(image.name.data(), image.name.size())));
        out.write<char>('\0');
        out.write<uint64_t>(image.observations.size());
        for (const Observation& observation : image.observations) {
            out.write<double>(observation.xy.x());
            out.write<double>(observation.xy.y());
            out.write<uint64_t>(observation.point3DId);
        }
    }
    return out.take();
}

std::vector<std::byte> pointsBytes(const Model& model) {
    ByteWriter out;
    out.write<uint64_t>(model.points.size());
    for (const auto& [id, point] : model.points) {
        out.write<uint64_t>(id);
        for (int i = 0; i < 3; ++i) out.write<double>(point.position[i]);
        for (uint8_t channel : point.colour) out.write<uint8_t>(channel);
        out.write<double>(point.error);
        out.write<uint64_t>(point.track.size());
        for (const TrackElement& element : point.track) {
            out.write<uint32_t>(element.imageId);
            out.write<uint32_t>(element.observationIndex);
        }
    }
    return out.take();
}

}  // namespace

Status writeBinaryModel(const Model& model, const fs::path& dir) {
    TESSERA_CHECK(validateModel(model, dir.string()));
    for (const auto& [id, image] : model.images)
        if (image.name.empty() || image.name.find('\0') != std::string::npos)
            return makeError("{}: image {} name is empty or contains a null byte",
                             (dir / "images.bin").string(), id);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot create folder: {}", dir.string(), ec.message());
    TESSERA_CHECK(writeFileAtomic(dir / "cameras.bin", camerasBytes(model)));
    TESSERA_CHECK(writeFileAtomic(dir / "images.bin", imagesBytes(model)));
    TESSERA_CHECK(writeFileAtomic(dir / "points3D.bin", pointsBytes(model)));
    return {};
}

}  // namespace tessera::colmap

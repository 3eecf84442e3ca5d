// COLMAP binary model reader (cameras.bin, images.bin, points3D.bin): little-endian, uint64
// counts, null-terminated names. Safe for untrusted input: every read is bounded, and every
// count is checked against the bytes left before anything is allocated; errors read
// "<file>: byte <offset>: <what>".
#include <cmath>
#include <cstring>

#include "colmap/ColmapModel.h"
#include "colmap/ModelScan.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

class Cursor {
public:
    Cursor(std::span<const std::byte> bytes, const fs::path& file)
        : m_bytes(bytes), m_file(file.string()) {}

    size_t offset() const { return m_offset; }
    size_t remaining() const { return m_bytes.size() - m_offset; }

    Error error(size_t offset, std::string_view what) const {
        return makeError("{}: byte {}: {}", m_file, offset, what);
    }

    template <class T>
    Result<T> read(std::string_view what) {
        if (sizeof(T) > remaining())
            return error(m_offset, fmt::format("truncated: {} needs {} bytes, {} left", what,
                                               sizeof(T), remaining()));
        T value;
        std::memcpy(&value, m_bytes.data() + m_offset, sizeof(T));
        m_offset += sizeof(T);
        return value;
    }

    Result<double> readFinite(std::string_view what) {
        const size_t at = m_offset;
        TESSERA_TRY(double value, read<double>(what));
        if (!std::isfinite(value)) return error(at, fmt::format("{} is not finite", what));
        return value;
    }

    // A count followed by records of at least minRecordBytes each: rejects counts that the
    // remaining bytes cannot hold, so a corrupt count never drives an allocation.
    Result<uint64_t> readCount(std::string_view what, uint64_t minRecordBytes) {
        const size_t at = m_offset;
        TESSERA_TRY(uint64_t count, read<uint64_t>(what));
        if (count > remaining() / minRecordBytes)
            return error(at, fmt::format("{} {} is too large for the {} bytes left", what, count,
                                         remaining()));
        return count;
    }

    Result<std::string> readName() {
        const size_t at = m_offset;
        for (size_t i = m_offset; i < m_bytes.size(); ++i) {
            if (m_bytes[i] == std::byte{0}) {
                std::string name(reinterpret_cast<const char*>(m_bytes.data() + m_offset),
                                 i - m_offset);
                m_offset = i + 1;
                return name;
            }
        }
        return error(at, "truncated: image name has no terminating null byte");
    }

    Status expectEnd() const {
        if (remaining() != 0)
            return error(m_offset,
                         fmt::format("{} unexpected bytes after the last record", remaining()));
        return {};
    }

private:
    std::span<const std::byte> m_bytes;
    std::string m_file;
    size_t m_offset = 0;
};

// Smallest record sizes, for the count checks.
constexpr uint64_t kCameraMinBytes = 4 + 4 + 8 + 8;
constexpr uint64_t kImageMinBytes = 4 + 7 * 8 + 4 + 1 + 8;
constexpr uint64_t kObservationBytes = 8 + 8 + 8;
constexpr uint64_t kPointMinBytes = 8 + 3 * 8 + 3 + 8 + 8;
constexpr uint64_t kTrackElementBytes = 4 + 4;

Status parseCameras(std::span<const std::byte> bytes, const fs::path& file, const RecordSink<Camera>& add) {
    Cursor in(bytes, file);
    TESSERA_TRY(uint64_t count, in.readCount("camera count", kCameraMinBytes));
    for (uint64_t c = 0; c < count; ++c) {
        const size_t at = in.offset();
        Camera camera;
        TESSERA_TRY(camera.id, in.read<uint32_t>("CAMERA_ID"));
        const size_t modelAt = in.offset();
        TESSERA_TRY(int32_t modelId, in.read<int32_t>("model id"));
        auto modelResult = cameraModelFromId(modelId);
        if (!modelResult) return in.error(modelAt, modelResult.error().message);
        camera.model = modelResult.value();
        TESSERA_TRY(camera.width, in.read<uint64_t>("WIDTH"));
        TESSERA_TRY(camera.height, in.read<uint64_t>("HEIGHT"));
        camera.params.resize(static_cast<size_t>(cameraModelParamCount(camera.model)));
        for (double& param : camera.params) {
            TESSERA_TRY(param, in.readFinite("camera parameter"));
        }
        if (Status added = add(std::move(camera)); !added) return in.error(at, added.error().message);
    }
    return in.expectEnd();
}

Status parseImages(std::span<const std::byte> bytes, const fs::path& file, const RecordSink<Image>& add,
                   PageDropper dropper) {
    Cursor in(bytes, file);
    TESSERA_TRY(uint64_t count, in.readCount("image count", kImageMinBytes));
    for (uint64_t n = 0; n < count; ++n) {
        const size_t at = in.offset();
        Image image;
        TESSERA_TRY(image.id, in.read<uint32_t>("IMAGE_ID"));
        double q[4];
        for (double& component : q) {
            TESSERA_TRY(component, in.readFinite("quaternion component"));
        }
        image.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
        if (image.rotation.squaredNorm() < 1e-12) return in.error(at + 4, "quaternion is zero");
        for (int i = 0; i < 3; ++i) {
            TESSERA_TRY(image.translation[i], in.readFinite("translation component"));
        }
        TESSERA_TRY(image.cameraId, in.read<uint32_t>("CAMERA_ID"));
        TESSERA_TRY(image.name, in.readName());
        TESSERA_TRY(uint64_t observations, in.readCount("observation count", kObservationBytes));
        image.observations.resize(observations);
        for (Observation& observation : image.observations) {
            TESSERA_TRY(observation.xy.x(), in.readFinite("X"));
            TESSERA_TRY(observation.xy.y(), in.readFinite("Y"));
            TESSERA_TRY(observation.point3DId, in.read<uint64_t>("POINT3D_ID"));
        }
        if (Status added = add(std::move(image)); !added) return in.error(at, added.error().message);
        dropper.at(in.offset());
    }
    return in.expectEnd();
}

Status parsePoints(std::span<const std::byte> bytes, const fs::path& file, const RecordSink<Point3D>& add,
                   PageDropper dropper) {
    Cursor in(bytes, file);
    TESSERA_TRY(uint64_t count, in.readCount("point count", kPointMinBytes));
    for (uint64_t n = 0; n < count; ++n) {
        const size_t at = in.offset();
        Point3D point;
        TESSERA_TRY(point.id, in.read<uint64_t>("POINT3D_ID"));
        if (point.id == kInvalidPoint3D) return in.error(at, "POINT3D_ID is the reserved -1");
        for (int i = 0; i < 3; ++i) {
            TESSERA_TRY(point.position[i], in.readFinite("coordinate"));
        }
        for (uint8_t& channel : point.colour) {
            TESSERA_TRY(channel, in.read<uint8_t>("colour"));
        }
        TESSERA_TRY(point.error, in.readFinite("ERROR"));
        TESSERA_TRY(uint64_t length, in.readCount("track length", kTrackElementBytes));
        point.track.resize(length);
        for (TrackElement& element : point.track) {
            TESSERA_TRY(element.imageId, in.read<uint32_t>("IMAGE_ID"));
            TESSERA_TRY(element.observationIndex, in.read<uint32_t>("POINT2D_IDX"));
        }
        if (Status added = add(std::move(point)); !added) return in.error(at, added.error().message);
        dropper.at(in.offset());
    }
    return in.expectEnd();
}

}  // namespace

Result<Model> readBinaryModel(const fs::path& dir) {
    TESSERA_TRY(auto cameras, readFile(dir / "cameras.bin"));
    TESSERA_TRY(auto images, readFile(dir / "images.bin"));
    TESSERA_TRY(auto points, readFile(dir / "points3D.bin"));
    return parseBinaryModel(cameras, images, points, dir);
}

Result<Model> parseBinaryModel(std::span<const std::byte> cameras,
                               std::span<const std::byte> images, std::span<const std::byte> points,
                               const fs::path& dir) {
    Model model;
    const ModelSinks sinks = modelSinks(model);
    TESSERA_CHECK(parseCameras(cameras, dir / "cameras.bin", sinks.camera));
    TESSERA_CHECK(parseImages(images, dir / "images.bin", sinks.image, {}));
    TESSERA_CHECK(parsePoints(points, dir / "points3D.bin", sinks.point, {}));
    TESSERA_CHECK(validateModel(model, (dir / "cameras.bin").string(),
                                (dir / "images.bin").string(), (dir / "points3D.bin").string()));
    return model;
}

Status scanBinaryModelFile(const fs::path& dir, ModelFile which, const ModelSinks& sinks) {
    const char* names[] = {"cameras.bin", "images.bin", "points3D.bin"};
    const fs::path file = dir / names[static_cast<int>(which)];
    TESSERA_TRY(const MappedFile mapped, MappedFile::open(file));
    switch (which) {
        case ModelFile::Cameras: return parseCameras(mapped.bytes(), file, sinks.camera);
        case ModelFile::Images: return parseImages(mapped.bytes(), file, sinks.image, PageDropper{&mapped});
        case ModelFile::Points: return parsePoints(mapped.bytes(), file, sinks.point, PageDropper{&mapped});
    }
    return {};
}

}  // namespace tessera::colmap

// COLMAP text model reader (cameras.txt, images.txt, points3D.txt). Safe for untrusted
// input: every malformed line gives "<file>:<line>: <what>".
#include <charconv>
#include <cmath>
#include <limits>

#include "colmap/ColmapModel.h"
#include "colmap/ModelScan.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Lines of a text file with their 1-based numbers.
class LineCursor {
public:
    explicit LineCursor(std::string_view text) : m_text(text) {}

    // The next line with surrounding white space removed; false at the end of the text.
    bool next(std::string_view& line) {
        if (m_pos >= m_text.size()) return false;
        size_t end = m_text.find('\n', m_pos);
        if (end == std::string_view::npos) end = m_text.size();
        line = m_text.substr(m_pos, end - m_pos);
        m_pos = end + 1;
        ++m_line;
        while (!line.empty() && isSpace(line.front())) line.remove_prefix(1);
        while (!line.empty() && isSpace(line.back())) line.remove_suffix(1);
        return true;
    }
    // The next line that is neither empty nor a comment.
    bool nextData(std::string_view& line) {
        while (next(line))
            if (!line.empty() && line.front() != '#') return true;
        return false;
    }
    size_t line() const { return m_line; }
    size_t position() const { return m_pos; }

private:
    std::string_view m_text;
    size_t m_pos = 0;
    size_t m_line = 0;
};

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        const size_t start = i;
        while (i < line.size() && !isSpace(line[i])) ++i;
        if (i > start) fields.push_back(line.substr(start, i - start));
    }
    return fields;
}

template <class T>
Result<T> parseInteger(std::string_view field, std::string_view what) {
    T value{};
    const char* end = field.data() + field.size();
    auto [ptr, ec] = std::from_chars(field.data(), end, value);
    if (ec == std::errc::result_out_of_range)
        return makeError("{} '{}' is out of range", what, field);
    if (ec != std::errc() || ptr != end) return makeError("{} '{}' is not an integer", what, field);
    return value;
}

Result<double> parseDouble(std::string_view field, std::string_view what) {
    double value = 0;
    const char* end = field.data() + field.size();
    auto [ptr, ec] = std::from_chars(field.data(), end, value);
    if (ec != std::errc() || ptr != end) return makeError("{} '{}' is not a number", what, field);
    if (!std::isfinite(value)) return makeError("{} '{}' is not finite", what, field);
    return value;
}

// COLMAP writes unmatched observations as -1.
Result<uint64_t> parsePointId(std::string_view field) {
    if (field == "-1") return kInvalidPoint3D;
    TESSERA_TRY(uint64_t id, parseInteger<uint64_t>(field, "POINT3D_ID"));
    if (id == kInvalidPoint3D) return makeError("POINT3D_ID '{}' is reserved", field);
    return id;
}

Error atLine(const fs::path& file, size_t line, const Error& error) {
    return error.withContext(fmt::format("{}:{}", file.string(), line));
}

Status parseCameras(std::string_view text, const fs::path& file, const RecordSink<Camera>& add) {
    LineCursor lines(text);
    std::string_view line;
    while (lines.nextData(line)) {
        auto parse = [&]() -> Status {
            const auto fields = splitFields(line);
            if (fields.size() < 4)
                return makeError("expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[], got {} fields",
                                 fields.size());
            Camera camera;
            TESSERA_TRY(camera.id, parseInteger<uint32_t>(fields[0], "CAMERA_ID"));
            TESSERA_TRY(camera.model, cameraModelFromName(fields[1]));
            TESSERA_TRY(camera.width, parseInteger<uint64_t>(fields[2], "WIDTH"));
            TESSERA_TRY(camera.height, parseInteger<uint64_t>(fields[3], "HEIGHT"));
            const size_t expected = static_cast<size_t>(cameraModelParamCount(camera.model));
            if (fields.size() - 4 != expected)
                return makeError("camera model {} takes {} parameters, got {}", fields[1], expected,
                                 fields.size() - 4);
            for (size_t i = 4; i < fields.size(); ++i) {
                TESSERA_TRY(double value, parseDouble(fields[i], "camera parameter"));
                camera.params.push_back(value);
            }
            return add(std::move(camera));
        };
        if (Status status = parse(); !status) return atLine(file, lines.line(), status.error());
    }
    return {};
}

Status parseImageLine(std::string_view line, Image& image) {
    const auto fields = splitFields(line);
    if (fields.size() != 10)
        return makeError("expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, got {} fields",
                         fields.size());
    TESSERA_TRY(image.id, parseInteger<uint32_t>(fields[0], "IMAGE_ID"));
    double q[4];
    for (int i = 0; i < 4; ++i) {
        TESSERA_TRY(q[i], parseDouble(fields[1 + i], "quaternion component"));
    }
    image.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    if (image.rotation.squaredNorm() < 1e-12) return makeError("quaternion is zero");
    for (int i = 0; i < 3; ++i) {
        TESSERA_TRY(image.translation[i], parseDouble(fields[5 + i], "translation component"));
    }
    TESSERA_TRY(image.cameraId, parseInteger<uint32_t>(fields[8], "CAMERA_ID"));
    image.name = std::string(fields[9]);
    return {};
}

Status parseObservations(std::string_view line, Image& image) {
    const auto fields = splitFields(line);
    if (fields.size() % 3 != 0)
        return makeError("expected (X Y POINT3D_ID) triples, got {} fields", fields.size());
    image.observations.resize(fields.size() / 3);
    for (size_t i = 0; i < image.observations.size(); ++i) {
        Observation& observation = image.observations[i];
        TESSERA_TRY(observation.xy.x(), parseDouble(fields[3 * i], "X"));
        TESSERA_TRY(observation.xy.y(), parseDouble(fields[3 * i + 1], "Y"));
        TESSERA_TRY(observation.point3DId, parsePointId(fields[3 * i + 2]));
    }
    return {};
}

Status parseImages(std::string_view text, const fs::path& file, const RecordSink<Image>& add,
                   PageDropper dropper) {
    LineCursor lines(text);
    std::string_view line;
    while (lines.nextData(line)) {
        Image image;
        if (Status status = parseImageLine(line, image); !status)
            return atLine(file, lines.line(), status.error());
        const size_t imageLine = lines.line();
        // The observations line follows directly; it is empty for an image without any.
        std::string_view points;
        if (lines.next(points)) {
            if (Status status = parseObservations(points, image); !status)
                return atLine(file, lines.line(), status.error());
        }
        if (Status added = add(std::move(image)); !added)
            return atLine(file, imageLine, added.error());
        dropper.at(lines.position());
    }
    return {};
}

Status parsePointLine(std::string_view line, Point3D& point) {
    const auto fields = splitFields(line);
    if (fields.size() < 8 || (fields.size() - 8) % 2 != 0)
        return makeError(
            "expected POINT3D_ID X Y Z R G B ERROR then (IMAGE_ID POINT2D_IDX) "
            "pairs, got {} fields",
            fields.size());
    TESSERA_TRY(point.id, parseInteger<uint64_t>(fields[0], "POINT3D_ID"));
    if (point.id == kInvalidPoint3D) return makeError("POINT3D_ID {} is reserved", point.id);
    for (int i = 0; i < 3; ++i) {
        TESSERA_TRY(point.position[i], parseDouble(fields[1 + i], "coordinate"));
    }
    for (int i = 0; i < 3; ++i) {
        TESSERA_TRY(point.colour[static_cast<size_t>(i)],
                    parseInteger<uint8_t>(fields[4 + static_cast<size_t>(i)], "colour"));
    }
    TESSERA_TRY(point.error, parseDouble(fields[7], "ERROR"));
    point.track.resize((fields.size() - 8) / 2);
    for (size_t i = 0; i < point.track.size(); ++i) {
        TESSERA_TRY(point.track[i].imageId, parseInteger<uint32_t>(fields[8 + 2 * i], "IMAGE_ID"));
        TESSERA_TRY(point.track[i].observationIndex,
                    parseInteger<uint32_t>(fields[9 + 2 * i], "POINT2D_IDX"));
    }
    return {};
}

Status parsePoints(std::string_view text, const fs::path& file, const RecordSink<Point3D>& add,
                   PageDropper dropper) {
    LineCursor lines(text);
    std::string_view line;
    while (lines.nextData(line)) {
        Point3D point;
        if (Status status = parsePointLine(line, point); !status)
            return atLine(file, lines.line(), status.error());
        if (Status added = add(std::move(point)); !added)
            return atLine(file, lines.line(), added.error());
        dropper.at(lines.position());
    }
    return {};
}

}  // namespace

Result<Model> readTextModel(const fs::path& dir) {
    // Each file is read just before it is parsed, so that the first problem is the one
    // reported (a malformed cameras.txt before a missing images.txt).
    Model model;
    const ModelSinks sinks = modelSinks(model);
    TESSERA_TRY(const std::string cameras, readTextFile(dir / "cameras.txt"));
    TESSERA_CHECK(parseCameras(cameras, dir / "cameras.txt", sinks.camera));
    TESSERA_TRY(const std::string images, readTextFile(dir / "images.txt"));
    TESSERA_CHECK(parseImages(images, dir / "images.txt", sinks.image, {}));
    TESSERA_TRY(const std::string points, readTextFile(dir / "points3D.txt"));
    TESSERA_CHECK(parsePoints(points, dir / "points3D.txt", sinks.point, {}));
    TESSERA_CHECK(validateModel(model, (dir / "cameras.txt").string(),
                                (dir / "images.txt").string(), (dir / "points3D.txt").string()));
    return model;
}

Result<Model> parseTextModel(std::string_view cameras, std::string_view images,
                             std::string_view points, const fs::path& dir) {
    Model model;
    const ModelSinks sinks = modelSinks(model);
    TESSERA_CHECK(parseCameras(cameras, dir / "cameras.txt", sinks.camera));
    TESSERA_CHECK(parseImages(images, dir / "images.txt", sinks.image, {}));
    TESSERA_CHECK(parsePoints(points, dir / "points3D.txt", sinks.point, {}));
    TESSERA_CHECK(validateModel(model, (dir / "cameras.txt").string(),
                                (dir / "images.txt").string(), (dir / "points3D.txt").string()));
    return model;
}

Status scanTextModelFile(const fs::path& dir, ModelFile which, const ModelSinks& sinks) {
    const char* names[] = {"cameras.txt", "images.txt", "points3D.txt"};
    const fs::path file = dir / names[static_cast<int>(which)];
    TESSERA_TRY(const MappedFile mapped, MappedFile::open(file));
    const std::string_view text(reinterpret_cast<const char*>(mapped.bytes().data()), mapped.bytes().size());
    switch (which) {
        case ModelFile::Cameras: return parseCameras(text, file, sinks.camera);
        case ModelFile::Images: return parseImages(text, file, sinks.image, PageDropper{&mapped});
        case ModelFile::Points: return parsePoints(text, file, sinks.point, PageDropper{&mapped});
    }
    return {};
}

}  // namespace tessera::colmap

#include "pipeline/DensePoints.h"

#include <charconv>
#include <sstream>
#include <string>

#include "tessera/core/ByteReader.h"
#include "tessera/core/FileIO.h"

namespace tessera::baker {
namespace fs = std::filesystem;

namespace {

struct PlyProperty {
    std::string name;
    std::string type;
    int size = 0;
};

int plyTypeSize(const std::string& t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
        t == "float32")
        return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}

double readScalar(const std::byte* p, const std::string& type) {
    if (type == "float" || type == "float32") {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    double v;
    std::memcpy(&v, p, 8);
    return v;
}

Result<std::vector<DensePoint>> parsePly(std::span<const std::byte> bytes, const std::string& where) {
    // Header: text lines up to "end_header\n".
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                                std::min<size_t>(bytes.size(), 64 * 1024));
    const size_t headerEnd = text.find("end_header\n");
    if (text.substr(0, 4) != "ply\n" || headerEnd == std::string_view::npos)
        return makeError("{}: not a PLY file (missing 'ply' or 'end_header')", where);
    std::istringstream header{std::string(text.substr(0, headerEnd))};
    std::string line, format;
    uint64_t vertexCount = 0;
    bool inVertex = false;
    std::vector<PlyProperty> props;
    int lineNo = 0;
    while (std::getline(header, line)) {
        ++lineNo;
        std::istringstream words(line);
        std::string key;
        words >> key;
        if (key == "format") {
            words >> format;
        } else if (key == "element") {
            std::string name;
            words >> name;
            inVertex = name == "vertex";
            if (inVertex && !(words >> vertexCount))
                return makeError("{}:{}: bad vertex count", where, lineNo);
        } else if (key == "property" && inVertex) {
            PlyProperty p;
            words >> p.type;
            if (p.type == "list")
                return makeError("{}:{}: list properties on vertices are not supported", where,
                                 lineNo);
            words >> p.name;
            p.size = plyTypeSize(p.type);
            if (p.size == 0) return makeError("{}:{}: unknown type '{}'", where, lineNo, p.type);
            props.push_back(p);
        }
    }
    int ix = -1, iy = -1, iz = -1;
    size_t stride = 0;
    std::vector<size_t> offsets;
    for (size_t i = 0; i < props.size(); ++i) {
        offsets.push_back(stride);
        stride += static_cast<size_t>(props[i].size);
        if (props[i].name == "x") ix = static_cast<int>(i);
        if (props[i].name == "y") iy = static_cast<int>(i);
        if (props[i].name == "z") iz = static_cast<int>(i);
    }
    if (ix < 0 || iy < 0 || iz < 0) return makeError("{}: vertices lack x, y or z", where);
    for (int i : {ix, iy, iz}) {
        const auto& t = props[static_cast<size_t>(i)].type;
        if (t != "float" && t != "float32" && t != "double" && t != "float64")
            return makeError("{}: coordinate '{}' must be float or double", where,
                             props[static_cast<size_t>(i)].name);
    }
    const size_t dataStart = headerEnd + std::string_view("end_header\n").size();
    std::vector<DensePoint> points;
    if (format == "binary_little_endian") {
        uint64_t need = 0;
        if (mulOverflows(vertexCount, stride, need) || need > bytes.size() - dataStart)
            return makeError("{}: {} vertices do not fit in the file", where, vertexCount);
        points.resize(vertexCount);
        for (uint64_t v = 0; v < vertexCount; ++v) {
            const std::byte* row = bytes.data() + dataStart + v * stride;
            points[v].position = Eigen::Vector3d(
                readScalar(row + offsets[static_cast<size_t>(ix)], props[static_cast<size_t>(ix)].type),
                readScalar(row + offsets[static_cast<size_t>(iy)], props[static_cast<size_t>(iy)].type),
                readScalar(row + offsets[static_cast<size_t>(iz)], props[static_cast<size_t>(iz)].type));
        }
    } else if (format == "ascii") {
        // Each vertex line needs at least 2 bytes per property: bounds the count.
        if (vertexCount > (bytes.size() - dataStart) / (2 * props.size()) + 1)
            return makeError("{}: {} vertices do not fit in the file", where, vertexCount);
        std::istringstream body(std::string(reinterpret_cast<const char*>(bytes.data()) + dataStart,
                                            bytes.size() - dataStart));
        points.resize(vertexCount);
        for (uint64_t v = 0; v < vertexCount; ++v) {
            std::vector<double> values(props.size());
            for (auto& value : values)
                if (!(body >> value))
                    return makeError("{}: vertex {}: malformed or missing values", where, v);
            points[v].position = Eigen::Vector3d(values[static_cast<size_t>(ix)],
                                                 values[static_cast<size_t>(iy)],
                                                 values[static_cast<size_t>(iz)]);
        }
    } else {
        return makeError("{}: unsupported PLY format '{}'", where, format);
    }
    for (const auto& p : points)
        if (!p.position.allFinite()) return makeError("{}: non-finite coordinate", where);
    return points;
}

Status parseVisibility(std::span<const std::byte> vis, const std::string& visName,
                       std::vector<DensePoint>& points) {
    ByteReader reader(vis, visName);
    TESSERA_TRY(uint64_t count, reader.read<uint64_t>());
    if (count != points.size())
        return makeError("{}: has {} points, the PLY has {}", visName, count, points.size());
    for (auto& p : points) {
        TESSERA_TRY(uint32_t n, reader.read<uint32_t>());
        if (static_cast<uint64_t>(n) * 4 > reader.remaining())
            return makeError("{}: visibility list of {} entries is truncated", visName, n);
        p.visibleIn.resize(n);
        for (auto& index : p.visibleIn) {
            TESSERA_TRY(index, reader.read<uint32_t>());
        }
    }
    return {};
}

}  // namespace

Result<std::vector<DensePoint>> readDensePoints(const fs::path& ply) {
    // The PLY is read and parsed before the .vis is looked for, so that a bad PLY is the
    // error reported even when the .vis is missing.
    TESSERA_TRY(const auto bytes, readFile(ply));
    TESSERA_TRY(auto points, parsePly(bytes, ply.string()));
    const fs::path visPath = fs::path(ply.string() + ".vis");
    TESSERA_TRY(const auto vis, readFile(visPath));
    TESSERA_CHECK(parseVisibility(vis, visPath.string(), points));
    return points;
}

Result<std::vector<DensePoint>> parseDensePoints(std::span<const std::byte> ply,
                                                 std::span<const std::byte> vis,
                                                 std::string_view plyName) {
    TESSERA_TRY(auto points, parsePly(ply, std::string(plyName)));
    TESSERA_CHECK(parseVisibility(vis, std::string(plyName) + ".vis", points));
    return points;
}

}  // namespace tessera::baker

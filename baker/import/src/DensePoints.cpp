#include "import/DensePoints.h"

#include <charconv>
#include <cstring>
#include <sstream>
#include <string>

#include "tessera/core/ByteReader.h"

namespace tessera::baker {
namespace fs = std::filesystem;

namespace {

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

template <class T>
T readAt(std::span<const std::byte> bytes, size_t at) {
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    return v;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

Result<DensePointReader> DensePointReader::open(const fs::path& ply) {
    DensePointReader r;
    r.m_plyName = ply.string();
    r.m_visName = ply.string() + ".vis";
    TESSERA_TRY(MappedFile plyFile, MappedFile::open(ply));
    r.m_plyFile.emplace(std::move(plyFile));
    r.m_ply = r.m_plyFile->bytes();
    TESSERA_CHECK(r.parseHeader());
    TESSERA_TRY(MappedFile visFile, MappedFile::open(r.m_visName));
    r.m_visFile.emplace(std::move(visFile));
    r.m_vis = r.m_visFile->bytes();
    TESSERA_CHECK(r.openVisibility());
    return r;
}

Result<DensePointReader> DensePointReader::fromBytes(std::span<const std::byte> ply, std::span<const std::byte> vis,
                                                     std::string_view plyName) {
    DensePointReader r;
    r.m_plyName = std::string(plyName);
    r.m_visName = std::string(plyName) + ".vis";
    r.m_ply = ply;
    r.m_vis = vis;
    TESSERA_CHECK(r.parseHeader());
    TESSERA_CHECK(r.openVisibility());
    return r;
}

Status DensePointReader::parseHeader() {
    const std::string& where = m_plyName;
    // Header: text lines up to "end_header\n".
    const std::string_view text(reinterpret_cast<const char*>(m_ply.data()), std::min<size_t>(m_ply.size(), 64 * 1024));
    const size_t headerEnd = text.find("end_header\n");
    if (text.substr(0, 4) != "ply\n" || headerEnd == std::string_view::npos)
        return makeError("{}: not a PLY file (missing 'ply' or 'end_header')", where);
    std::istringstream header{std::string(text.substr(0, headerEnd))};
    std::string line, format;
    bool inVertex = false;
    struct Declared {
        std::string name, type;
        int size = 0;
    };
    std::vector<Declared> props;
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
            if (inVertex && !(words >> m_count)) return makeError("{}:{}: bad vertex count", where, lineNo);
        } else if (key == "property" && inVertex) {
            Declared p;
            words >> p.type;
            if (p.type == "list")
                return makeError("{}:{}: list properties on vertices are not supported", where, lineNo);
            words >> p.name;
            p.size = plyTypeSize(p.type);
            if (p.size == 0) return makeError("{}:{}: unknown type '{}'", where, lineNo, p.type);
            props.push_back(p);
        }
    }
    int found[3] = {-1, -1, -1};
    // Colour: uchar red, green and blue, or none (any other type is ignored, as are the
    // other properties).
    static constexpr std::array<std::string_view, 3> kColourNames = {"red", "green", "blue"};
    int colourFound = 0;
    size_t stride = 0;
    for (size_t i = 0; i < props.size(); ++i) {
        for (int c = 0; c < 3; ++c)
            if (props[i].name == std::string(1, static_cast<char>('x' + c))) {
                found[c] = static_cast<int>(i);
                m_xyz[static_cast<size_t>(c)] = {props[i].type, stride};
                m_xyzIndex[static_cast<size_t>(c)] = i;
            }
        for (size_t c = 0; c < 3; ++c)
            if (props[i].name == kColourNames[c] && (props[i].type == "uchar" || props[i].type == "uint8")) {
                m_rgbOffset[c] = stride;
                m_rgbIndex[c] = i;
                ++colourFound;
            }
        stride += static_cast<size_t>(props[i].size);
    }
    if (found[0] < 0 || found[1] < 0 || found[2] < 0) return makeError("{}: vertices lack x, y or z", where);
    m_hasColour = colourFound == 3;
    for (int c = 0; c < 3; ++c) {
        const std::string& t = m_xyz[static_cast<size_t>(c)].type;
        if (t != "float" && t != "float32" && t != "double" && t != "float64")
            return makeError("{}: coordinate '{}' must be float or double", where, static_cast<char>('x' + c));
    }
    m_stride = stride;
    m_properties = props.size();
    m_plyAt = headerEnd + std::string_view("end_header\n").size();
    const uint64_t body = m_ply.size() - m_plyAt;
    if (format == "binary_little_endian") {
        uint64_t need = 0;
        if (mulOverflows(m_count, static_cast<uint64_t>(stride), need) || need > body)
            return makeError("{}: {} vertices do not fit in the file", where, m_count);
    } else if (format == "ascii") {
        // Each vertex line needs at least 2 bytes per property: bounds the count.
        m_ascii = true;
        if (m_count > body / (2 * props.size()) + 1)
            return makeError("{}: {} vertices do not fit in the file", where, m_count);
    } else {
        return makeError("{}: unsupported PLY format '{}'", where, format);
    }
    return {};
}

Status DensePointReader::openVisibility() {
    if (m_vis.size() < 8)
        return makeError("{}: truncated at byte 0 (need 8 more, have {})", m_visName, m_vis.size());
    const uint64_t count = readAt<uint64_t>(m_vis, 0);
    if (count != m_count) return makeError("{}: has {} points, the PLY has {}", m_visName, count, m_count);
    m_visAt = 8;
    return {};
}

Result<double> DensePointReader::nextAsciiValue() {
    const char* text = reinterpret_cast<const char*>(m_ply.data());
    while (m_plyAt < m_ply.size() && isSpace(text[m_plyAt])) ++m_plyAt;
    size_t at = m_plyAt;
    if (at < m_ply.size() && text[at] == '+') ++at;  // as an istream reads a number
    double value = 0;
    const auto [end, ec] = std::from_chars(text + at, text + m_ply.size(), value);
    if (ec != std::errc() || at == m_ply.size()) return makeError("malformed or missing values");
    m_plyAt = static_cast<size_t>(end - text);
    return value;
}

Result<Eigen::Vector3d> DensePointReader::nextVertex(std::array<uint8_t, 3>& rgb) {
    Eigen::Vector3d p;
    rgb = {0, 0, 0};
    if (!m_ascii) {
        const std::byte* row = m_ply.data() + m_plyAt;
        for (int c = 0; c < 3; ++c)
            p[c] = readScalar(row + m_xyz[static_cast<size_t>(c)].offset, m_xyz[static_cast<size_t>(c)].type);
        if (m_hasColour)
            for (size_t c = 0; c < 3; ++c) rgb[c] = static_cast<uint8_t>(row[m_rgbOffset[c]]);
        m_plyAt += m_stride;
        return p;
    }
    for (size_t i = 0; i < m_properties; ++i) {
        auto value = nextAsciiValue();
        if (!value) return makeError("{}: vertex {}: malformed or missing values", m_plyName, m_read);
        for (int c = 0; c < 3; ++c)
            if (m_xyzIndex[static_cast<size_t>(c)] == i) p[c] = *value;
        if (m_hasColour)
            for (size_t c = 0; c < 3; ++c)
                if (m_rgbIndex[c] == i) {
                    if (!(*value >= 0 && *value <= 255))
                        return makeError("{}: vertex {}: colour {} is not a uchar", m_plyName, m_read, *value);
                    rgb[c] = static_cast<uint8_t>(*value);
                }
    }
    return p;
}

Result<bool> DensePointReader::next(DensePoint& point) {
    if (m_read == m_count) return false;
    TESSERA_TRY(point.position, nextVertex(point.rgb));
    if (!point.position.allFinite()) return makeError("{}: vertex {}: non-finite coordinate", m_plyName, m_read);
    if (m_vis.size() - m_visAt < 4)
        return makeError("{}: truncated at byte {} (point {} of {})", m_visName, m_visAt, m_read, m_count);
    const uint32_t n = readAt<uint32_t>(m_vis, m_visAt);
    m_visAt += 4;
    if (static_cast<uint64_t>(n) * 4 > m_vis.size() - m_visAt)
        return makeError("{}: visibility list of {} entries is truncated", m_visName, n);
    point.visibleIn.resize(n);
    if (n > 0) std::memcpy(point.visibleIn.data(), m_vis.data() + m_visAt, 4 * static_cast<size_t>(n));
    m_visAt += 4 * static_cast<size_t>(n);
    ++m_read;
    return true;
}

void DensePointReader::dropPages() const {
    if (m_plyFile) m_plyFile->dropPages();
    if (m_visFile) m_visFile->dropPages();
}

namespace {

Result<std::vector<DensePoint>> readAll(DensePointReader& reader) {
    std::vector<DensePoint> points;
    points.reserve(reader.size());
    DensePoint p;
    for (;;) {
        TESSERA_TRY(const bool more, reader.next(p));
        if (!more) break;
        points.push_back(std::move(p));
    }
    return points;
}

}  // namespace

Result<std::vector<DensePoint>> readDensePoints(const fs::path& ply) {
    TESSERA_TRY(DensePointReader reader, DensePointReader::open(ply));
    return readAll(reader);
}

Result<std::vector<DensePoint>> parseDensePoints(std::span<const std::byte> ply, std::span<const std::byte> vis,
                                                 std::string_view plyName) {
    TESSERA_TRY(DensePointReader reader, DensePointReader::fromBytes(ply, vis, plyName));
    return readAll(reader);
}

}  // namespace tessera::baker

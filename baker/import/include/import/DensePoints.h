#pragma once
// Dense points with visibility: a PLY point cloud (x, y, z; other properties ignored) and
// a COLMAP-style visibility file beside it (`<ply>.vis`: uint64 point count, then per point
// a uint32 count followed by that many uint32 image indices). Indices refer to the model's
// images sorted by image id (COLMAP's dense workspace order). The colour comes from uchar
// red, green and blue properties where the PLY has them (COLMAP's and our densify's do).

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/FileIO.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

struct DensePoint {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    std::vector<uint32_t> visibleIn;  // image indices (see above)
    std::array<uint8_t, 3> rgb{};     // 0 where the PLY has no colour (hasColour())
};

// Reads the points one at a time from the mapped files, so that the import of a cloud of
// millions of points holds one point, not the cloud. ascii or binary_little_endian PLY
// vertices. Safe for untrusted input: the header and both counts are checked when it opens
// (the PLY first, so that a bad PLY is the error reported even when the .vis is missing),
// each point's values and list when it is read; errors name the file.
class DensePointReader {
public:
    static Result<DensePointReader> open(const std::filesystem::path& ply);
    // On the two files' contents already in memory (they must outlive the reader); `plyName`
    // names the PLY in errors (the visibility file is named `<plyName>.vis`).
    static Result<DensePointReader> fromBytes(std::span<const std::byte> ply, std::span<const std::byte> vis,
                                              std::string_view plyName);

    uint64_t size() const { return m_count; }
    // Whether the vertices have uchar red, green and blue properties.
    bool hasColour() const { return m_hasColour; }
    // The next point into `point`; false after the last.
    Result<bool> next(DensePoint& point);
    // Takes the pages read so far out of the resident set (mapped files only).
    void dropPages() const;

private:
    struct Property {
        std::string type;
        size_t offset = 0;
    };
    DensePointReader() = default;
    Status parseHeader();
    Status openVisibility();
    Result<Eigen::Vector3d> nextVertex(std::array<uint8_t, 3>& rgb);
    Result<double> nextAsciiValue();

    std::optional<MappedFile> m_plyFile, m_visFile;
    std::span<const std::byte> m_ply, m_vis;
    std::string m_plyName, m_visName;
    bool m_ascii = false;
    uint64_t m_count = 0, m_read = 0;
    size_t m_stride = 0, m_properties = 0;
    std::array<Property, 3> m_xyz;   // binary: the coordinates' types and offsets in a row
    std::array<size_t, 3> m_xyzIndex{};  // ascii: which values of a line they are
    bool m_hasColour = false;
    std::array<size_t, 3> m_rgbOffset{};  // binary: red, green, blue offsets in a row
    std::array<size_t, 3> m_rgbIndex{};   // ascii: which values of a line they are
    size_t m_plyAt = 0, m_visAt = 0;
};

// The whole cloud, through DensePointReader.
Result<std::vector<DensePoint>> readDensePoints(const std::filesystem::path& ply);
Result<std::vector<DensePoint>> parseDensePoints(std::span<const std::byte> ply,
                                                 std::span<const std::byte> vis,
                                                 std::string_view plyName);

}  // namespace tessera::baker

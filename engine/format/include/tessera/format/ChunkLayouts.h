#pragma once
// The .tpk scene package on disk: the ONE definition of every byte layout, shared by the
// writer and the reader (docs/package-format.md describes the same bytes in prose). All
// values little-endian. The fixed records below are both the on-disk layout and the
// decoded in-memory type: they are copied in and out with memcpy (never by reinterpreting
// a mapping), and static_asserts pin their sizes so a change cannot go unnoticed.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace tessera::format {

static_assert(std::endian::native == std::endian::little,
              "the package layouts are little-endian and copied with memcpy");

// "\x89TPK\r\n\x1a\n": the high byte catches 7-bit transfers, CR LF and LF catch newline
// conversion, ^Z stops a DOS `type`.
inline constexpr std::array<uint8_t, 8> kMagic = {0x89, 'T', 'P', 'K', '\r', '\n', 0x1a, '\n'};
inline constexpr uint16_t kMajorVersion = 1;  // incompatible changes bump this
inline constexpr uint16_t kMinorVersion = 2;  // additive changes bump this
// 1.1 added MESH (label 3, DEPTH_MESHES chunks, a fourth entry in the per-label records);
// 1.0 packages are read as packages without meshes (PackageReader converts their records).

inline constexpr uint32_t kSceneLevel = 0xFFFFFFFFu;  // view index of scene-level chunks
inline constexpr uint32_t kChunkRequired = 1u << 0;   // TocEntry::flags
inline constexpr uint64_t kChunkAlignment = 64;
inline constexpr uint64_t kLargeChunkAlignment = 4096;
inline constexpr uint64_t kLargeChunkThreshold = 64 * 1024;  // image/label chunks >= this

// Caps on untrusted sizes, checked before anything is allocated.
inline constexpr uint32_t kMaxImageSide = 16384;
inline constexpr uint32_t kMaxViews = 65536;
inline constexpr uint32_t kMaxChunks = 1u << 20;
inline constexpr uint64_t kMaxChunkRawSize = 1ull << 31;  // 2 GiB (a 16384^2 label map)
inline constexpr uint64_t kMaxTotalRawSize = 1ull << 34;  // 16 GiB
inline constexpr uint32_t kMaxNameLength = 4096;

struct FileHeader {
    std::array<uint8_t, 8> magic;
    uint16_t major;
    uint16_t minor;
    uint32_t flags;     // none defined in 1.x; readers ignore unknown bits
    uint64_t fileSize;  // must equal the actual size: catches truncation and appending
    uint64_t tocOffset;
    uint32_t chunkCount;
    uint32_t viewCount;
    uint64_t tocHash;     // xxh3-64 of the chunkCount * 64 TOC bytes
    uint64_t headerHash;  // xxh3-64 of these 64 bytes with headerHash zeroed
    uint64_t reserved;    // zero
};
static_assert(sizeof(FileHeader) == 64 && std::is_trivially_copyable_v<FileHeader>);

enum class ChunkType : uint32_t {
    Metadata = 1,          // scene-level JSON
    Camera = 2,            // per view
    ColourImage = 3,       // per view, JPEG/PNG
    LabelMap = 4,          // per view, zstd
    Superpixels = 5,       // per view
    Labels = 6,            // per view
    DepthSamples = 7,      // per view, zstd
    WarpMeshes = 8,        // per view, draco
    LikelihoodTerms = 9,   // per view, zstd
    LabelStatistics = 10,  // scene-level
    DepthMeshes = 11,      // per view, zstd (1.1)
};
inline constexpr uint32_t kLastKnownChunkType = 11;

enum class Codec : uint32_t { None = 0, Zstd = 1, Draco = 2, Jpeg = 3, Png = 4, Json = 5 };
inline constexpr uint32_t kLastKnownCodec = 5;

struct TocEntry {
    uint32_t type;
    uint32_t flags;
    uint32_t codec;
    uint32_t view;        // kSceneLevel for scene-level chunks
    uint64_t offset;      // from the start of the file
    uint64_t storedSize;  // bytes in the file
    uint64_t rawSize;     // bytes after decoding the codec
    uint64_t elementCount;
    uint32_t elementStride;
    uint32_t reserved;     // zero
    uint64_t contentHash;  // xxh3-64 of the stored bytes
};
static_assert(sizeof(TocEntry) == 64 && std::is_trivially_copyable_v<TocEntry>);

std::string_view chunkTypeName(uint32_t type);
std::string_view codecName(uint32_t codec);
bool isKnownChunkType(uint32_t type);
bool isSceneLevelType(ChunkType type);

// ---- Chunk contents -------------------------------------------------------------------

// Camera (codec None): CameraHeader, then nameLength bytes of UTF-8 (the image name).
struct CameraHeader {
    uint32_t width;
    uint32_t height;
    uint32_t nameLength;
    uint32_t reserved;
    double fx, fy, cx, cy;
    std::array<double, 4> rotation;     // COLMAP world-to-camera quaternion w, x, y, z
    std::array<double, 3> translation;  // COLMAP world-to-camera translation
};
static_assert(sizeof(CameraHeader) == 104 && std::is_trivially_copyable_v<CameraHeader>);

// ColourImage (codec Jpeg or Png), LabelMap (codec Zstd; raw = header + width*height u32):
// both start with this 16-byte header.
struct ImageHeader {
    uint32_t width;
    uint32_t height;
    uint64_t reserved;
};
static_assert(sizeof(ImageHeader) == 16);

// Superpixels (codec None): elementCount records; record i has id i.
inline constexpr uint32_t kSuperpixelHasPlane = 1u << 0;
inline constexpr uint32_t kSuperpixelSyntheticDepth = 1u << 1;
inline constexpr uint32_t kSuperpixelSky = 1u << 2;
inline constexpr uint32_t kSuperpixelNoDepth = 1u << 3;

// MESH (1.1): the superpixel as a grid of fixed 3D vertices at its view's per-pixel depth
// (DEPTH_MESHES), drawn like PLAN's quad but with a depth per vertex.
enum class RenderLabel : uint8_t { Fplan = 0, Plan = 1, Swarp = 2, Mesh = 3 };
inline constexpr uint32_t kLabelCount = 4;
inline constexpr uint32_t kLabelCount10 = 3;  // labels of a 1.0 package's records

struct LabelLikelihood {
    float logGeom;   // summed log p_geom over the evaluated target views
    float logPhoto;  // summed log p_photo
    float logPosterior;
    bool operator==(const LabelLikelihood&) const = default;
};

struct SuperpixelRecord {
    uint32_t id;
    int32_t x0, y0, x1, y1;  // bounding box, inclusive-exclusive
    uint32_t pixelCount;
    uint32_t flags;
    uint32_t realSamples;
    uint32_t syntheticSamples;
    uint32_t targetViewsEvaluated;
    float fplanDepth;
    std::array<std::array<float, 3>, 4> fplanQuad;  // world xyz
    std::array<float, 4> planPlane;                 // world normal xyz, d
    std::array<std::array<float, 3>, 4> planQuad;   // world xyz
    float planInlierRatio;
    std::array<LabelLikelihood, kLabelCount> likelihood;  // FPLAN, PLAN, SWARP, MESH
    // 1.2, per label (FPLAN, PLAN, SWARP, MESH): the superpixel's photo-consistency, the RMS
    // colour error of the label's mapping into its target views over the pixels that land
    // visible inside them (median over the targets), encoded by encodePhotoError; 0: not
    // evaluated (every record of a 1.0 or 1.1 package, whose layout has `reserved` here).
    std::array<uint8_t, kLabelCount> photoError;
    bool operator==(const SuperpixelRecord&) const = default;
};
static_assert(sizeof(SuperpixelRecord) == 212 && std::is_trivially_copyable_v<SuperpixelRecord>);
inline constexpr uint32_t kSuperpixelRecordSize10 = 200;  // 1.0: three likelihoods

// SuperpixelRecord::photoError: an RMS error in [0, 1] (colour in [0, 1]) as 1 + 254 * rms,
// rounded, 1..255; a negative one (not evaluated) as 0. decodePhotoError gives -1 for 0.
inline constexpr uint8_t kPhotoErrorUnknown = 0;
inline uint8_t encodePhotoError(double rms) {
    if (!(rms >= 0)) return kPhotoErrorUnknown;
    return static_cast<uint8_t>(1 + static_cast<int>(std::lround(std::min(rms, 1.0) * 254.0)));
}
inline double decodePhotoError(uint8_t code) {
    return code == kPhotoErrorUnknown ? -1.0 : (code - 1) / 254.0;
}

// Labels (codec None): one RenderLabel byte per superpixel.

// DepthSamples (codec Zstd): elementCount records.
inline constexpr uint32_t kDepthSampleSynthetic = 1u << 0;
inline constexpr uint64_t kNoPointId = ~0ull;
struct DepthSample {
    float x, y;   // source-image pixel position
    float depth;  // camera z
    uint32_t superpixel;
    uint32_t flags;
    uint32_t reserved;
    uint64_t pointId;  // COLMAP point id, kNoPointId for synthetic samples
    bool operator==(const DepthSample&) const = default;
};
static_assert(sizeof(DepthSample) == 32 && std::is_trivially_copyable_v<DepthSample>);

// WarpMeshes (codec Draco): WarpMeshHeader, rangeCount WarpMeshRange, then the Draco
// bytes (sequential encoding, 2D positions, empty when vertexCount is 0). rawSize counts
// header + ranges + 8 bytes per vertex + 12 per triangle (the decoded size).
struct WarpMeshHeader {
    uint32_t rangeCount;
    uint32_t vertexCount;
    uint32_t triangleCount;
    uint32_t quantizationBits;
};
static_assert(sizeof(WarpMeshHeader) == 16);
struct WarpMeshRange {
    uint32_t superpixel;
    uint32_t firstVertex, vertexCount;
    uint32_t firstTriangle, triangleCount;
    bool operator==(const WarpMeshRange&) const = default;
};
static_assert(sizeof(WarpMeshRange) == 20 && std::is_trivially_copyable_v<WarpMeshRange>);

// LikelihoodTerms (codec Zstd): elementCount records.
struct LikelihoodTerm {
    uint32_t superpixel;
    uint32_t targetView;
    std::array<float, kLabelCount> logGeom;
    std::array<float, kLabelCount> logPhoto;
    bool operator==(const LikelihoodTerm&) const = default;
};
static_assert(sizeof(LikelihoodTerm) == 40 && std::is_trivially_copyable_v<LikelihoodTerm>);
inline constexpr uint32_t kLikelihoodTermSize10 = 32;  // 1.0: three labels

// LabelStatistics (scene-level, codec None): one record per view.
struct ViewLabelCounts {
    uint32_t view;
    std::array<uint32_t, kLabelCount> counts;  // superpixels per label
    bool operator==(const ViewLabelCounts&) const = default;
};
static_assert(sizeof(ViewLabelCounts) == 20 && std::is_trivially_copyable_v<ViewLabelCounts>);
inline constexpr uint32_t kViewLabelCountsSize10 = 16;  // 1.0: three labels

// DepthMeshes (1.1, codec Zstd): DepthMeshHeader, meshCount DepthMeshRecord (elementCount),
// then depthCount floats. Superpixel s's mesh is a grid of cols x rows square cells of
// `cellSize` pixels whose corner (0, 0) is source pixel (x0, y0); its (cols+1)(rows+1)
// vertex depths (camera z, row-major) start at firstDepth. Each cell is two triangles,
// (00, 10, 11) and (00, 11, 01); the label map masks what lies outside the superpixel.
struct DepthMeshHeader {
    uint32_t meshCount;
    uint32_t depthCount;
    float cellSize;  // pixels, > 0
    uint32_t reserved;
};
static_assert(sizeof(DepthMeshHeader) == 16);
struct DepthMeshRecord {
    uint32_t superpixel;
    int32_t x0, y0;  // source pixel of vertex (0, 0)
    uint32_t cols, rows;
    uint32_t firstDepth;
    bool operator==(const DepthMeshRecord&) const = default;
};
static_assert(sizeof(DepthMeshRecord) == 24 && std::is_trivially_copyable_v<DepthMeshRecord>);
inline constexpr uint32_t kMaxDepthMeshCells = 4096;  // per side: caps an untrusted grid

}  // namespace tessera::format

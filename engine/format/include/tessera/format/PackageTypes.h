#pragma once
// Decoded, in-memory contents of a scene package's chunks: plain structs with vectors.
// Fixed-size records (SuperpixelRecord, DepthSample, ...) are defined in ChunkLayouts.h.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tessera/format/ChunkLayouts.h"

namespace tessera::format {

struct CameraRecord {
    std::string name;  // the image name
    uint32_t width = 0;
    uint32_t height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0;
    std::array<double, 4> rotation{1, 0, 0, 0};  // world-to-camera quaternion w, x, y, z
    std::array<double, 3> translation{0, 0, 0};
    bool operator==(const CameraRecord&) const = default;
};

enum class ImageCodec : uint8_t { Jpeg, Png };

// Encoded image bytes as stored; decoding them is the user's job.
struct ColourImage {
    ImageCodec codec = ImageCodec::Jpeg;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<std::byte> bytes;
    bool operator==(const ColourImage&) const = default;
};

struct LabelMap {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint32_t> ids;  // row-major superpixel id per pixel
    bool operator==(const LabelMap&) const = default;
};

// The SWARP triangle meshes of one view: positions in source-image pixels; ranges say
// which vertices and triangles belong to which superpixel. Triangle indices are global
// (into `vertices`) and stay inside their superpixel's vertex range.
struct WarpMeshes {
    std::vector<std::array<float, 2>> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;
    std::vector<WarpMeshRange> ranges;
    bool operator==(const WarpMeshes&) const = default;
};

// The MESH grids of one view (ChunkLayouts.h DepthMeshes); vertex (c, r) of mesh m lies at
// source pixel (x0 + c * cellSize, y0 + r * cellSize) at depth
// depths[firstDepth + r * (cols + 1) + c].
struct DepthMeshes {
    float cellSize = 0;
    std::vector<DepthMeshRecord> meshes;
    std::vector<float> depths;
    bool operator==(const DepthMeshes&) const = default;
};

// Everything a view may carry; absent optionals write no chunk.
struct ViewContent {
    CameraRecord camera;  // always present
    std::optional<ColourImage> image;
    std::optional<LabelMap> labelMap;
    std::optional<std::vector<SuperpixelRecord>> superpixels;
    std::optional<std::vector<uint8_t>> labels;  // RenderLabel per superpixel
    std::optional<std::vector<DepthSample>> depthSamples;
    std::optional<WarpMeshes> warpMeshes;
    std::optional<std::vector<LikelihoodTerm>> likelihoodTerms;
    std::optional<DepthMeshes> depthMeshes;
};

using LabelStatistics = std::vector<ViewLabelCounts>;

}  // namespace tessera::format

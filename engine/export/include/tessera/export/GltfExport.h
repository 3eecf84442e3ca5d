#pragma once
// One input view's geometry as a glTF 2.0 binary (.glb), for inspection in any glTF viewer:
// every superpixel as the surface its label renders it with at the input camera — FPLAN and
// PLAN as their quads (a 4x4 grid of ray-plane intersections of the box, so the texture
// mapping stays close to the true projective one), SWARP as its warp mesh with each vertex
// unprojected at the superpixel's FPLAN (median) depth, falling back to the FPLAN quad where
// a superpixel has no mesh. Textured from one atlas holding each superpixel's bounding-box
// crop of the input image with its superpixel mask as alpha (alphaMode MASK), one material
// per label ("FPLAN", "PLAN", "SWARP", "MESH": its depth grid) tinted with the label colour at 25 %.
//
// Shared by tessera-bake export-gltf (the stored labels) and tessera-edit (the edited ones):
// it lives in engine/ and needs only the package format and the ibr geometry.

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "tessera/core/Result.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/PackageTypes.h"
#include "tessera/ibr/Camera.h"

namespace tessera::exporter {

struct GltfExportStats {
    std::array<uint32_t, 4> superpixels{};  // per label
    uint32_t triangles = 0;
    uint32_t vertices = 0;
    int atlasWidth = 0, atlasHeight = 0;
    uint64_t bytes = 0;
};

// One decoded view, as the caller holds it (the editor keeps its views decoded).
struct GltfViewInput {
    std::string source;  // the package, for error messages
    uint32_t index = 0;
    std::string name;    // the view's image name: the glTF scene's name
    ibr::Camera camera;
    int width = 0, height = 0;
    std::span<const uint8_t> rgba;                        // width * height * 4
    std::span<const uint32_t> labelIds;                   // width * height
    std::span<const format::SuperpixelRecord> superpixels;
    const format::WarpMeshes* meshes = nullptr;
    const format::DepthMeshes* depthMeshes = nullptr;  // MESH grids; none: MESH drawn as FPLAN
    std::span<const uint8_t> labels;                      // one per superpixel
};

// Written atomically. Errors name the package and view (bad input) or the output file.
Result<GltfExportStats> exportViewGltf(const GltfViewInput& view, const std::filesystem::path& out);

// Decodes view `view` of the package and exports it with `labels` (the stored ones when empty).
Result<GltfExportStats> exportPackageViewGltf(const format::PackageReader& reader, uint32_t view,
                                              std::span<const uint8_t> labels,
                                              const std::filesystem::path& out);

}  // namespace tessera::exporter

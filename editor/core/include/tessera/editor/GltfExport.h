#pragma once
// One input view's geometry as a glTF 2.0 binary (.glb), for inspection in any glTF viewer:
// every superpixel as the surface its label renders it with at the input camera — FPLAN and
// PLAN as their quads (a 4x4 grid of ray-plane intersections of the box, so the texture
// mapping stays close to the true projective one), SWARP as its warp mesh with each vertex
// unprojected at the superpixel's FPLAN (median) depth, falling back to the FPLAN quad where
// a superpixel has no mesh. Textured from one atlas holding each superpixel's bounding-box
// crop of the input image with its superpixel mask as alpha (alphaMode MASK), one material
// per label ("FPLAN", "PLAN", "SWARP") tinted with the label colour at 25 %.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/editor/EditorScene.h"

namespace tessera::editor {

struct GltfExportStats {
    std::array<uint32_t, 3> superpixels{};  // per label
    uint32_t triangles = 0;
    uint32_t vertices = 0;
    int atlasWidth = 0, atlasHeight = 0;
    uint64_t bytes = 0;
};

// labels: the view's labels (the stored or the edited ones). Written atomically.
Result<GltfExportStats> exportViewGltf(const EditorScene& scene, uint32_t view,
                                       std::span<const uint8_t> labels,
                                       const std::filesystem::path& out);

}  // namespace tessera::editor

#include "tessera/export/GltfExport.h"

#include <stb_image.h>
#include <stb_image_write.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "tessera/core/FileIO.h"
#include "tessera/format/LabelColours.h"
#include "tessera/ibr/PackageCamera.h"
#include "tessera/ibr/Quad.h"

namespace tessera::exporter {
namespace {

constexpr int kGrid = 4;       // quads are exported as kGrid x kGrid cells
constexpr int kGutter = 1;     // transparent pixels between atlas crops (no bleeding)
using format::kLabelNames;

struct Rect {
    int x = 0, y = 0, w = 0, h = 0;
};

// Shelf packing of the superpixels' bounding boxes (tallest first) into rows of a fixed width.
std::vector<Rect> packAtlas(std::span<const format::SuperpixelRecord> sps, int& width, int& height) {
    double area = 0;
    int widest = 1;
    for (const auto& r : sps) {
        area += double(r.x1 - r.x0 + kGutter) * double(r.y1 - r.y0 + kGutter);
        widest = std::max(widest, r.x1 - r.x0 + kGutter);
    }
    width = std::max(widest, static_cast<int>(std::ceil(std::sqrt(area) * 1.1)));
    std::vector<size_t> order(sps.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return sps[a].y1 - sps[a].y0 > sps[b].y1 - sps[b].y0;
    });
    std::vector<Rect> rects(sps.size());
    int x = 0, y = 0, row = 0;
    for (size_t i : order) {
        const int w = sps[i].x1 - sps[i].x0, h = sps[i].y1 - sps[i].y0;
        if (x + w + kGutter > width) {
            x = 0;
            y += row;
            row = 0;
        }
        rects[i] = {x, y, w, h};
        x += w + kGutter;
        row = std::max(row, h + kGutter);
    }
    height = std::max(1, y + row);
    return rects;
}

struct Primitive {
    std::vector<float> positions, uvs;
    std::vector<uint32_t> indices;
    uint32_t vertexCount() const { return static_cast<uint32_t>(positions.size() / 3); }
    void add(const Eigen::Vector3d& p, double u, double v) {
        positions.insert(positions.end(), {float(p.x()), float(p.y()), float(p.z())});
        uvs.insert(uvs.end(), {float(u), float(v)});
    }
};

struct Builder {
    const ibr::Camera& camera;
    int atlasWidth, atlasHeight;

    // Atlas UV of source-image pixel position (x, y) of a superpixel placed at `rect`.
    std::pair<double, double> uv(const format::SuperpixelRecord& r, const Rect& rect, double x, double y) const {
        return {(rect.x + (x - r.x0)) / atlasWidth, (rect.y + (y - r.y0)) / atlasHeight};
    }

    // The box as a kGrid x kGrid grid on `plane`; false when a ray misses it.
    bool addQuad(Primitive& prim, const format::SuperpixelRecord& r, const Rect& rect, const ibr::Plane& plane) const {
        std::vector<Eigen::Vector3d> points;
        for (int j = 0; j <= kGrid; ++j)
            for (int i = 0; i <= kGrid; ++i) {
                const double x = r.x0 + (r.x1 - r.x0) * double(i) / kGrid;
                const double y = r.y0 + (r.y1 - r.y0) * double(j) / kGrid;
                auto hit = ibr::intersectPixelRay(camera, {x, y}, plane);
                if (!hit) return false;
                points.push_back(*hit);
            }
        const uint32_t base = prim.vertexCount();
        for (int j = 0; j <= kGrid; ++j)
            for (int i = 0; i <= kGrid; ++i) {
                const double x = r.x0 + (r.x1 - r.x0) * double(i) / kGrid;
                const double y = r.y0 + (r.y1 - r.y0) * double(j) / kGrid;
                const auto [u, v] = uv(r, rect, x, y);
                prim.add(points[size_t(j * (kGrid + 1) + i)], u, v);
            }
        for (int j = 0; j < kGrid; ++j)
            for (int i = 0; i < kGrid; ++i) {
                const uint32_t a = base + uint32_t(j * (kGrid + 1) + i), b = a + 1;
                const uint32_t c = a + uint32_t(kGrid + 1), d = c + 1;
                prim.indices.insert(prim.indices.end(), {a, c, b, b, c, d});
            }
        return true;
    }

    void addMesh(Primitive& prim, const format::SuperpixelRecord& r, const Rect& rect,
                 const format::WarpMeshes& meshes, const format::WarpMeshRange& range) const {
        const uint32_t base = prim.vertexCount();
        for (uint32_t i = 0; i < range.vertexCount; ++i) {
            const auto& p = meshes.vertices[range.firstVertex + i];
            const auto [u, v] = uv(r, rect, p[0], p[1]);
            prim.add(camera.unproject({p[0], p[1]}, r.fplanDepth), u, v);
        }
        for (uint32_t t = 0; t < range.triangleCount; ++t) {
            const auto& tri = meshes.triangles[range.firstTriangle + t];
            for (uint32_t k : {tri[0], tri[2], tri[1]}) prim.indices.push_back(base + (k - range.firstVertex));
        }
    }

    // MESH: the grid's vertices at their depths, each cell the format's two triangles.
    void addDepthMesh(Primitive& prim, const format::SuperpixelRecord& r, const Rect& rect,
                      const format::DepthMeshes& grids, const format::DepthMeshRecord& m) const {
        const uint32_t base = prim.vertexCount(), stride = m.cols + 1;
        for (uint32_t j = 0; j <= m.rows; ++j)
            for (uint32_t i = 0; i <= m.cols; ++i) {
                const double x = m.x0 + grids.cellSize * i, y = m.y0 + grids.cellSize * j;
                const auto [u, v] = uv(r, rect, x, y);
                prim.add(camera.unproject({x, y}, grids.depths[m.firstDepth + j * stride + i]), u, v);
            }
        for (uint32_t j = 0; j < m.rows; ++j)
            for (uint32_t i = 0; i < m.cols; ++i) {
                const uint32_t a = base + j * stride + i, b = a + 1, d = a + stride, c = d + 1;
                prim.indices.insert(prim.indices.end(), {a, c, b, a, d, c});  // as addQuad winds
            }
    }
};

// Appends bytes to the buffer (4-byte aligned) and returns their buffer view.
int addBufferView(tinygltf::Model& model, const void* data, size_t bytes, int target) {
    auto& buffer = model.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), p, p + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& model, int view, int componentType, size_t count, int type,
                std::vector<double> min = {}, std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.count = count;
    a.type = type;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
}

void appendPng(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* p = static_cast<const unsigned char*>(data);
    out->insert(out->end(), p, p + size);
}

// The atlas: each superpixel's box of the input image, alpha = its mask.
std::vector<uint8_t> buildAtlas(const GltfViewInput& in, const std::vector<Rect>& rects, int atlasWidth,
                                int atlasHeight) {
    std::vector<uint8_t> atlas(size_t(atlasWidth) * size_t(atlasHeight) * 4, 0);
    const int w = in.width;
    for (size_t s = 0; s < in.superpixels.size(); ++s) {
        const auto& r = in.superpixels[s];
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) {
                const size_t src = size_t(y) * size_t(w) + size_t(x);
                const size_t dst = (size_t(rects[s].y + y - r.y0) * size_t(atlasWidth) + size_t(rects[s].x + x - r.x0)) * 4;
                std::memcpy(&atlas[dst], &in.rgba[src * 4], 3);
                atlas[dst + 3] = in.labelIds[src] == s ? 255 : 0;
            }
    }
    return atlas;
}

// Each superpixel's surface in the primitive of its label: MESH its depth grid, SWARP its warp
// mesh, PLAN its plane, and FPLAN (or any of them without its data) its fronto-parallel quad.
std::array<Primitive, format::kLabelCount> buildPrimitives(const GltfViewInput& in, const std::vector<Rect>& rects,
                                                           GltfExportStats& stats) {
    const format::WarpMeshes& meshes = *in.meshes;
    const auto& labels = in.labels;
    std::vector<const format::WarpMeshRange*> meshOf(in.superpixels.size(), nullptr);
    for (const auto& range : meshes.ranges)
        if (range.superpixel < meshOf.size() && range.vertexCount > 0) meshOf[range.superpixel] = &range;
    const ibr::Camera& camera = in.camera;
    const Builder builder{camera, stats.atlasWidth, stats.atlasHeight};
    std::vector<const format::DepthMeshRecord*> gridOf(in.superpixels.size(), nullptr);
    if (in.depthMeshes)
        for (const auto& m : in.depthMeshes->meshes)
            if (m.superpixel < gridOf.size()) gridOf[m.superpixel] = &m;
    std::array<Primitive, format::kLabelCount> prims;
    for (size_t s = 0; s < in.superpixels.size(); ++s) {
        const auto& r = in.superpixels[s];
        if (r.pixelCount == 0) continue;
        const auto label = std::min<uint8_t>(labels[s], uint8_t(format::kLabelCount - 1));
        bool done = false;
        if (label == uint8_t(format::RenderLabel::Mesh) && gridOf[s] && r.fplanDepth > 0) {
            builder.addDepthMesh(prims[label], r, rects[s], *in.depthMeshes, *gridOf[s]);
            done = true;
        } else if (label == 2 && meshOf[s] && r.fplanDepth > 0) {
            builder.addMesh(prims[label], r, rects[s], meshes, *meshOf[s]);
            done = true;
        } else if (label == 1 && (r.flags & format::kSuperpixelHasPlane)) {
            ibr::Plane plane;
            plane.normal = Eigen::Vector3d(r.planPlane[0], r.planPlane[1], r.planPlane[2]);
            plane.d = r.planPlane[3];
            done = builder.addQuad(prims[label], r, rects[s], plane);
        }
        if (!done && r.fplanDepth > 0 && std::isfinite(r.fplanDepth))
            done = builder.addQuad(prims[label], r, rects[s], ibr::frontoParallelPlane(camera, r.fplanDepth));
        if (done) ++stats.superpixels[label];
    }
    return prims;
}

// The atlas as the model's one PNG image, sampler and texture; false when it cannot be encoded.
bool addAtlasTexture(tinygltf::Model& model, const std::vector<uint8_t>& atlas, int atlasWidth, int atlasHeight) {
    std::vector<unsigned char> png;
    if (!stbi_write_png_to_func(appendPng, &png, atlasWidth, atlasHeight, 4, atlas.data(), atlasWidth * 4))
        return false;
    tinygltf::Image image;
    image.name = "atlas";
    image.mimeType = "image/png";
    image.bufferView = addBufferView(model, png.data(), png.size(), 0);
    model.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    model.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = 0;
    texture.sampler = 0;
    model.textures.push_back(texture);
    return true;
}

// Label l's material (the atlas tinted by the label's colour, alpha-masked).
tinygltf::Material labelMaterial(size_t l) {
    tinygltf::Material material;
    material.name = kLabelNames[l];
    const auto& c = format::kLabelColoursRgb8[l];
    const auto tint = [](uint8_t v) { return 0.75 + 0.25 * double(v) / 255.0; };
    material.pbrMetallicRoughness.baseColorFactor = {tint(c[0]), tint(c[1]), tint(c[2]), 1.0};
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.pbrMetallicRoughness.metallicFactor = 0;
    material.pbrMetallicRoughness.roughnessFactor = 1;
    material.alphaMode = "MASK";
    material.alphaCutoff = 0.5;
    material.doubleSided = true;
    return material;
}

// Label l's primitive as a mesh and its node in the scene (material l).
void addLabelMesh(tinygltf::Model& model, tinygltf::Scene& scene, size_t l, const Primitive& p) {
    std::vector<double> lo(3, 1e300), hi(3, -1e300);
    for (size_t i = 0; i < p.positions.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], double(p.positions[i]));
        hi[i % 3] = std::max(hi[i % 3], double(p.positions[i]));
    }
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = addAccessor(
        model, addBufferView(model, p.positions.data(), p.positions.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, p.vertexCount(), TINYGLTF_TYPE_VEC3, lo, hi);
    prim.attributes["TEXCOORD_0"] = addAccessor(
        model, addBufferView(model, p.uvs.data(), p.uvs.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, p.vertexCount(), TINYGLTF_TYPE_VEC2);
    prim.indices = addAccessor(
        model, addBufferView(model, p.indices.data(), p.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, p.indices.size(), TINYGLTF_TYPE_SCALAR);
    prim.material = static_cast<int>(l);
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = kLabelNames[l];
    mesh.primitives.push_back(prim);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = kLabelNames[l];
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
}

}  // namespace

Result<GltfExportStats> exportViewGltf(const GltfViewInput& in, const std::filesystem::path& out) {
    const std::string& name = in.source;
    const uint32_t view = in.index;
    const size_t pixels = size_t(std::max(0, in.width)) * size_t(std::max(0, in.height));
    if (in.rgba.size() != pixels * 4 || in.labelIds.size() != pixels)
        return makeError("{}: view {}: the image or label map is not {}x{}", name, view, in.width, in.height);
    if (in.labels.size() != in.superpixels.size())
        return makeError("{}: view {}: {} labels for {} superpixels", name, view, in.labels.size(), in.superpixels.size());
    if (!in.meshes) return makeError("{}: view {}: no warp meshes given", name, view);

    GltfExportStats stats;
    const auto rects = packAtlas(in.superpixels, stats.atlasWidth, stats.atlasHeight);
    const std::vector<uint8_t> atlas = buildAtlas(in, rects, stats.atlasWidth, stats.atlasHeight);
    const std::array<Primitive, format::kLabelCount> prims = buildPrimitives(in, rects, stats);

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "tessera export-gltf";
    model.buffers.resize(1);
    if (!addAtlasTexture(model, atlas, stats.atlasWidth, stats.atlasHeight))
        return makeError("{}: view {}: could not encode the texture atlas", name, view);

    tinygltf::Scene gltfScene;
    gltfScene.name = in.name;
    for (size_t l = 0; l < prims.size(); ++l) {
        model.materials.push_back(labelMaterial(l));
        const Primitive& p = prims[l];
        if (p.indices.empty()) continue;
        addLabelMesh(model, gltfScene, l, p);
        stats.triangles += static_cast<uint32_t>(p.indices.size() / 3);
        stats.vertices += p.vertexCount();
    }
    model.scenes.push_back(gltfScene);
    model.defaultScene = 0;

    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, false, true))
        return makeError("{}: could not serialise the glTF", out.string());
    const std::string bytes = stream.str();
    stats.bytes = bytes.size();
    TESSERA_CHECK(writeFileAtomic(out, std::as_bytes(std::span(bytes.data(), bytes.size()))));
    return stats;
}

Result<GltfExportStats> exportPackageViewGltf(const format::PackageReader& reader, uint32_t view,
                                              std::span<const uint8_t> labels,
                                              const std::filesystem::path& out) {
    if (view >= reader.viewCount())
        return makeError("{}: no view {} (the package has {})", reader.name(), view, reader.viewCount());
    TESSERA_TRY(const auto record, reader.camera(view));
    TESSERA_TRY(const auto image, reader.colourImage(view));
    int w = 0, h = 0, channels = 0;
    stbi_uc* decoded = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(image.bytes.data()),
                                             static_cast<int>(image.bytes.size()), &w, &h, &channels, 4);
    if (!decoded)
        return makeError("{}: view {}: the colour image does not decode ({})", reader.name(), view, stbi_failure_reason());
    const std::vector<uint8_t> rgba(decoded, decoded + size_t(w) * size_t(h) * 4);
    stbi_image_free(decoded);
    TESSERA_TRY(const auto labelMap, reader.labelMap(view));
    if (int(labelMap.width) != w || int(labelMap.height) != h)
        return makeError("{}: view {}: the label map is {}x{}, the image {}x{}", reader.name(), view, labelMap.width,
                         labelMap.height, w, h);
    TESSERA_TRY(const auto superpixels, reader.superpixels(view));
    TESSERA_TRY(const auto meshes, reader.warpMeshes(view));
    TESSERA_TRY(const auto depthMeshes, reader.depthMeshes(view));
    std::vector<uint8_t> stored;
    if (labels.empty()) {
        TESSERA_TRY(stored, reader.labels(view));
        labels = stored;
    }
    GltfViewInput in;
    in.source = reader.name();
    in.index = view;
    in.name = record.name;
    in.camera = ibr::cameraFromRecord(record);
    in.width = w;
    in.height = h;
    in.rgba = rgba;
    in.labelIds = labelMap.ids;
    in.superpixels = superpixels;
    in.meshes = &meshes;
    in.depthMeshes = depthMeshes ? &*depthMeshes : nullptr;
    in.labels = labels;
    return exportViewGltf(in, out);
}

}  // namespace tessera::exporter

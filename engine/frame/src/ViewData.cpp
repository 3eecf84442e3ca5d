#include "tessera/frame/ViewData.h"

#include <stb_image.h>

#include <cmath>
#include <cstring>

#include "tessera/frame/RenderSettings.h"
#include "tessera/frame/SeamFill.h"
#include "tessera/ibr/BlendWeights.h"

namespace tessera::frame {
namespace {

constexpr double kSyntheticSampleWeight = 0.5;  // as the baker (GeometryOptions)

enum class Method { None, FPlan, Plan, SWarp, Mesh };

gpu::QuadRecord quadRecord(const std::array<std::array<float, 3>, 4>& corners, uint32_t word) {
    gpu::QuadRecord q{};
    gpu::vec4* out[4] = {&q.corner0, &q.corner1, &q.corner2, &q.corner3};
    for (size_t c = 0; c < 4; ++c) *out[c] = {corners[c][0], corners[c][1], corners[c][2], 1.0f};
    q.ids = {word, 0, 0, 0};
    return q;
}

// The blend confidence code of a superpixel drawn with `label`: from the bake's
// photo-consistency of that label, else of FPLAN (MESH is scored only when it may be
// chosen), else full (a package before 1.2, or a superpixel no other view saw).
int confidenceCode(const format::SuperpixelRecord& sp, format::RenderLabel label) {
    double rms = format::decodePhotoError(sp.photoError[size_t(label)]);
    if (rms < 0) rms = format::decodePhotoError(sp.photoError[size_t(format::RenderLabel::Fplan)]);
    return ibr::blendConfidenceCode(float(rms));
}

// The superpixel word a method draws with (SuperpixelDraw::words).
uint32_t wordFor(const SuperpixelDraw& d, Method m) {
    return d.words[size_t(int(m) - int(Method::FPlan))];
}

Method methodFor(RenderMode mode, uint8_t label, const SuperpixelDraw& d) {
    const bool hasWarp = d.warp >= 0, hasMesh = d.meshCount > 0;
    switch (mode) {
        case RenderMode::FPlan: return Method::FPlan;
        case RenderMode::Plan: return d.hasPlane ? Method::Plan : Method::FPlan;
        case RenderMode::SWarp: return hasWarp ? Method::SWarp : Method::FPlan;
        case RenderMode::Mesh: return hasMesh ? Method::Mesh : Method::FPlan;
        case RenderMode::Selective:
            if (label == uint8_t(format::RenderLabel::Plan) && d.hasPlane) return Method::Plan;
            if (label == uint8_t(format::RenderLabel::Swarp) && hasWarp) return Method::SWarp;
            if (label == uint8_t(format::RenderLabel::Mesh) && hasMesh) return Method::Mesh;
            return Method::FPlan;
    }
    return Method::FPlan;
}

Result<std::vector<uint8_t>> decodeImage(const format::ColourImage& image, uint32_t width,
                                         uint32_t height, const std::string& what) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(image.bytes.data()),
                                            int(image.bytes.size()), &w, &h, &channels, 4);
    if (!pixels) return makeError("{}: cannot decode the image: {}", what, stbi_failure_reason());
    std::vector<uint8_t> rgba(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    if (uint32_t(w) != width || uint32_t(h) != height)
        return makeError("{}: image is {}x{}, the camera says {}x{}", what, w, h, width, height);
    return rgba;
}

}  // namespace

uint64_t hostBytesOf(const ViewData& view) {
    uint64_t bytes = sizeof(ViewData) + view.rgba.capacity() +
                     (view.labelIds.capacity() + view.seamOwners.capacity()) * sizeof(uint32_t) +
                     (view.quads.capacity() + view.meshCells.capacity()) * sizeof(gpu::QuadRecord) +
                     view.draws.capacity() * sizeof(SuperpixelDraw) +
                     view.labels.capacity() + view.depthImage.nearest.capacity() * sizeof(float);
    for (const ModeBatches& m : view.modes) bytes += m.warps.capacity() * sizeof(uint32_t);
    const WarpGpuData& g = view.warpGpu;
    bytes += g.headers.capacity() * sizeof(gpu::WarpHeader) +
             g.samples.capacity() * sizeof(gpu::WarpSampleRecord) +
             g.vertices.capacity() * sizeof(gpu::WarpVertexRecord) +
             g.triangles.capacity() * sizeof(gpu::uvec4) + g.operatorWeights.capacity() * sizeof(float) +
             view.warpDraws.capacity() * sizeof(gpu::uvec4);
    for (const SuperpixelWarp& w : view.warps)
        bytes += sizeof(SuperpixelWarp) + w.system.bytes() + w.sourceVertices.capacity() * sizeof(Eigen::Vector2d) +
                 w.triangles.capacity() * sizeof(w.triangles[0]) + w.worldPoints.capacity() * sizeof(Eigen::Vector3d);
    return bytes;
}

namespace {

// Warp systems: the package mesh as a one-cell grid (locateInMesh then searches all
// triangles, at load time only), samples weighted as the baker weighs them. Returns each
// superpixel's warp (its index in view.warps), -1 for those without.
std::vector<int> buildWarps(ViewData& view, const std::vector<format::SuperpixelRecord>& superpixels,
                            const std::vector<format::DepthSample>& samples, const format::WarpMeshes& meshes) {
    const size_t n = superpixels.size();
    // Samples grouped by superpixel (the reader checked the ids are in range).
    std::vector<std::vector<const format::DepthSample*>> bySuperpixel(n);
    for (const auto& s : samples)
        if (s.superpixel < n) bySuperpixel[s.superpixel].push_back(&s);

    std::vector<int> warpOf(n, -1);
    for (const auto& range : meshes.ranges) {
        if (range.superpixel >= n || range.triangleCount == 0) continue;
        const auto& sp = superpixels[range.superpixel];
        if (sp.flags & format::kSuperpixelNoDepth) continue;
        ibr::WarpMesh mesh;
        mesh.box = ibr::PixelBox::fromPixels(sp.x0, sp.y0, sp.x1 - 1, sp.y1 - 1);
        mesh.cols = mesh.rows = 1;
        mesh.cellWidth = std::max(1.0, mesh.box.width());
        mesh.cellHeight = std::max(1.0, mesh.box.height());
        mesh.cellTriangle = {-1};
        for (uint32_t v = 0; v < range.vertexCount; ++v) {
            const auto& p = meshes.vertices[range.firstVertex + v];
            mesh.vertices.emplace_back(p[0], p[1]);
        }
        for (uint32_t t = 0; t < range.triangleCount; ++t) {
            const auto& tri = meshes.triangles[range.firstTriangle + t];
            mesh.triangles.push_back({tri[0] - range.firstVertex, tri[1] - range.firstVertex,
                                      tri[2] - range.firstVertex});
        }
        std::vector<Eigen::Vector2d> sources;
        std::vector<double> weights;
        std::vector<Eigen::Vector3d> world;
        for (const auto* s : bySuperpixel[range.superpixel]) {
            const Eigen::Vector2d pixel(s->x, s->y);
            sources.push_back(pixel);
            weights.push_back((s->flags & format::kDepthSampleSynthetic) ? kSyntheticSampleWeight
                                                                           : 1.0);
            world.push_back(view.camera.unproject(pixel, s->depth));
        }
        if (sources.empty()) continue;
        auto system = ibr::WarpSystem::build(mesh, sources, weights);
        if (!system) continue;  // drawn as FPLAN instead, as the contract says
        const auto sourceDepth = ibr::medianDepth(view.camera, world);
        if (!sourceDepth) continue;
        warpOf[range.superpixel] = int(view.warps.size());
        view.warps.push_back(SuperpixelWarp{range.superpixel,
                                             superpixelWord(range.superpixel,
                                                            confidenceCode(sp, format::RenderLabel::Swarp)),
                                             std::move(system).value(),
                                             std::move(mesh.vertices), std::move(mesh.triangles),
                                             std::move(world), *sourceDepth});
    }
    return warpOf;
}

// Each superpixel's flags, quads and the words its methods draw with.
void buildDraws(ViewData& view, const std::vector<format::SuperpixelRecord>& superpixels,
                const std::vector<int>& warpOf) {
    const size_t n = superpixels.size();
    view.draws.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const auto& sp = superpixels[i];
        SuperpixelDraw& d = view.draws[i];
        d.hasDepth = (sp.flags & format::kSuperpixelNoDepth) == 0;
        d.hasPlane = (sp.flags & format::kSuperpixelHasPlane) != 0;
        d.warp = warpOf[i];
        d.fplanQuad = sp.fplanQuad;
        d.planQuad = sp.planQuad;
        for (format::RenderLabel l : {format::RenderLabel::Fplan, format::RenderLabel::Plan,
                                      format::RenderLabel::Swarp, format::RenderLabel::Mesh})
            d.words[size_t(l)] = superpixelWord(uint32_t(i), confidenceCode(sp, l));
    }
}

void buildSeamOwners(ViewData& view) {
    const size_t n = view.draws.size();
    // Each superpixel's depth in the view's camera: its FPLAN quad's, fronto-parallel, so
    // any corner gives it.
    std::vector<float> depth(n, 0.0f);
    for (size_t i = 0; i < n; ++i)
        if (view.draws[i].hasDepth) {
            const auto& c = view.draws[i].fplanQuad[0];
            depth[i] = float(view.camera.depthOf(Eigen::Vector3d(c[0], c[1], c[2])));
        }
    view.seamOwners = seamFillOwners(view.labelIds, view.width, view.height, depth);
}

// MESH: each grid's vertices pushed out to their depths once, here; a cell is a quad
// record whose two triangles (0, 1, 2) and (0, 2, 3) are the format's (00, 10, 11) and
// (00, 11, 01). Only the cells that hold a pixel the superpixel draws (its own, or its
// seam fill fringe) are kept: the grid spans the superpixel's box, and the others would
// be rasterised only for the label mask to discard every fragment.
void buildMeshCells(ViewData& view, const format::DepthMeshes& meshes) {
    const double cell = meshes.cellSize;
    for (const format::DepthMeshRecord& m : meshes.meshes) {
        SuperpixelDraw& d = view.draws[m.superpixel];
        if (!d.hasDepth) continue;
        const uint32_t stride = m.cols + 1;
        auto corner = [&](uint32_t c, uint32_t r) {
            const Eigen::Vector2d pixel(m.x0 + cell * c, m.y0 + cell * r);
            const Eigen::Vector3d w =
                view.camera.unproject(pixel, meshes.depths[m.firstDepth + r * stride + c]);
            return std::array<float, 3>{float(w.x()), float(w.y()), float(w.z())};
        };
        // The cell's source pixels, and one more on each side: a fragment on the cell's
        // edge may take its texel from the neighbour's side.
        auto drawsIn = [&](uint32_t c, uint32_t r) {
            const int64_t w = view.width, h = view.height;
            const int64_t x0 = std::max<int64_t>(int64_t(std::floor(m.x0 + cell * c)) - 1, 0);
            const int64_t y0 = std::max<int64_t>(int64_t(std::floor(m.y0 + cell * r)) - 1, 0);
            const int64_t x1 = std::min<int64_t>(int64_t(std::ceil(m.x0 + cell * (c + 1))) + 1, w);
            const int64_t y1 = std::min<int64_t>(int64_t(std::ceil(m.y0 + cell * (r + 1))) + 1, h);
            for (int64_t y = y0; y < y1; ++y)
                for (int64_t x = x0; x < x1; ++x) {
                    const size_t p = size_t(y) * view.width + size_t(x);
                    if (view.labelIds[p] == m.superpixel ||
                        (p < view.seamOwners.size() && view.seamOwners[p] == m.superpixel))
                        return true;
                }
            return false;
        };
        d.meshFirst = uint32_t(view.meshCells.size());
        for (uint32_t r = 0; r < m.rows; ++r)
            for (uint32_t c = 0; c < m.cols; ++c)
                if (drawsIn(c, r))
                    view.meshCells.push_back(quadRecord(
                        {corner(c, r), corner(c + 1, r), corner(c + 1, r + 1), corner(c, r + 1)},
                        wordFor(d, Method::Mesh)));
        d.meshCount = uint32_t(view.meshCells.size()) - d.meshFirst;
    }
}

}  // namespace

Result<std::shared_ptr<ViewData>> loadViewData(const format::PackageReader& reader, uint32_t view,
                                               const std::vector<uint8_t>* labelsOverride,
                                               bool deviceWarp) {
    const std::string what = fmt::format("{}: view {}", reader.name(), view);
    auto data = std::make_shared<ViewData>();
    data->index = view;
    TESSERA_TRY(auto camera, reader.camera(view));
    data->camera = ibr::cameraFromRecord(camera);
    data->width = camera.width;
    data->height = camera.height;
    TESSERA_TRY(auto image, reader.colourImage(view));
    TESSERA_TRY(data->rgba, decodeImage(image, camera.width, camera.height, what));
    TESSERA_TRY(auto labelMap, reader.labelMap(view));
    if (labelMap.width != camera.width || labelMap.height != camera.height)
        return makeError("{}: label map is {}x{}, the image {}x{}", what, labelMap.width,
                         labelMap.height, camera.width, camera.height);
    data->labelIds = std::move(labelMap.ids);
    TESSERA_TRY(auto superpixels, reader.superpixels(view));
    std::vector<uint8_t> labels;
    if (labelsOverride) {
        labels = *labelsOverride;
    } else {
        TESSERA_TRY(labels, reader.labels(view));
    }
    TESSERA_TRY(auto samples, reader.depthSamples(view));
    TESSERA_TRY(auto meshes, reader.warpMeshes(view));
    TESSERA_TRY(auto depthMeshes, reader.depthMeshes(view));
    const size_t n = superpixels.size();
    if (labels.size() != n)
        return makeError("{}: {} labels for {} superpixels", what, labels.size(), n);
    // A layer carries the id in kSuperpixelIdBits (the confidence above it).
    if (n > (size_t(1) << gpu::kSuperpixelIdBits))
        return makeError("{}: {} superpixels, more than the renderer draws per view (2^{})", what, n,
                         gpu::kSuperpixelIdBits);

    const std::vector<int> warpOf = buildWarps(*data, superpixels, samples, meshes);

    data->deviceWarp = deviceWarp;
    if (deviceWarp) data->warpGpu = buildWarpGpuData(*data);

    buildDraws(*data, superpixels, warpOf);
    buildSeamOwners(*data);
    if (depthMeshes) buildMeshCells(*data, *depthMeshes);
    data->depthImage = viewDepthImage(data->camera, data->width, data->height, data->labelIds,
                                      data->draws);
    rebuildBatches(*data, labels);
    return data;
}

uint32_t superpixelWord(uint32_t id, int confidenceCode) {
    return id | (uint32_t(confidenceCode) << gpu::kSuperpixelIdBits);
}

Status checkLabels(size_t superpixels, std::span<const uint8_t> labels, const std::string& what) {
    if (labels.size() != superpixels)
        return makeError("{}: {} labels for {} superpixels", what, labels.size(), superpixels);
    for (size_t i = 0; i < labels.size(); ++i)
        if (labels[i] >= format::kLabelCount)
            return makeError("{}: superpixel {} has label {} (not FPLAN, PLAN, SWARP or MESH)", what, i,
                             int(labels[i]));
    return {};
}

std::vector<uint32_t> labelTexels(const ViewData& view) {
    std::vector<uint32_t> labels(view.labelIds.size() * 2, kNoSeamOwner);
    for (size_t i = 0; i < view.labelIds.size(); ++i) {
        labels[2 * i] = view.labelIds[i];
        if (i < view.seamOwners.size()) labels[2 * i + 1] = view.seamOwners[i];
    }
    return labels;
}

void rebuildBatches(ViewData& data, std::span<const uint8_t> labels) {
    data.labels.assign(labels.begin(), labels.end());
    data.quads.clear();
    data.warpDraws.clear();
    const size_t n = data.draws.size();
    for (RenderMode mode : kAllModes) {
        ModeBatches& batches = data.modes[size_t(mode)];
        batches = {};
        for (Method pass : {Method::FPlan, Method::Plan}) {
            const auto first = uint32_t(data.quads.size());
            for (size_t i = 0; i < n; ++i) {
                const SuperpixelDraw& d = data.draws[i];
                if (!d.hasDepth) continue;
                if (methodFor(mode, data.labels[i], d) != pass) continue;
                data.quads.push_back(
                    quadRecord(pass == Method::Plan ? d.planQuad : d.fplanQuad, wordFor(d, pass)));
            }
            const auto count = uint32_t(data.quads.size()) - first;
            (pass == Method::FPlan ? batches.fplanFirst : batches.planFirst) = first;
            (pass == Method::FPlan ? batches.fplanCount : batches.planCount) = count;
        }
        batches.meshFirst = uint32_t(data.quads.size());
        for (size_t i = 0; i < n; ++i) {
            const SuperpixelDraw& d = data.draws[i];
            if (!d.hasDepth || methodFor(mode, data.labels[i], d) != Method::Mesh) continue;
            data.quads.insert(data.quads.end(), data.meshCells.begin() + d.meshFirst,
                              data.meshCells.begin() + d.meshFirst + d.meshCount);
            ++batches.meshSuperpixels;
        }
        batches.meshCount = uint32_t(data.quads.size()) - batches.meshFirst;
        for (size_t i = 0; i < n; ++i) {
            const SuperpixelDraw& d = data.draws[i];
            if (d.hasDepth && methodFor(mode, data.labels[i], d) == Method::SWarp)
                batches.warps.push_back(uint32_t(d.warp));
        }
        batches.warpDrawFirst = uint32_t(data.warpDraws.size());
        for (uint32_t w : batches.warps) {
            data.warpDraws.push_back({w, batches.warpVertexCount, 0, 0});
            batches.warpVertexCount += 3 * uint32_t(data.warps[w].triangles.size());
        }
        batches.warpDrawCount = uint32_t(batches.warps.size());
    }
    if (data.quads.empty()) data.quads.push_back(gpu::QuadRecord{});  // no empty buffers
    if (data.warpDraws.empty()) data.warpDraws.push_back({});
}

}  // namespace tessera::frame

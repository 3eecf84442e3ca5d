#pragma once
// A small, fully populated scene package for the format tests and the fixture generator.
// Everything is computed from the view index, so the content is the same on every run.

#include <cmath>

#include "tessera/format/PackageWriter.h"

namespace tessera::format::testing {

inline constexpr uint32_t kSampleWidth = 32;
inline constexpr uint32_t kSampleHeight = 24;
inline constexpr uint32_t kSampleViews = 2;

// Superpixels: a 2x2 grid of 16x12 blocks.
inline ViewContent sampleView(uint32_t v) {
    ViewContent view;
    view.camera.name = "view_" + std::to_string(v) + ".jpg";
    view.camera.width = kSampleWidth;
    view.camera.height = kSampleHeight;
    view.camera.fx = 30.0 + v;
    view.camera.fy = 30.5 + v;
    view.camera.cx = 16.0;
    view.camera.cy = 12.0;
    const double angle = 0.1 * v;
    view.camera.rotation = {std::cos(angle / 2), 0.0, std::sin(angle / 2), 0.0};
    view.camera.translation = {0.25 * v, -0.5, 1.0};

    ColourImage image;
    image.codec = v % 2 == 0 ? ImageCodec::Jpeg : ImageCodec::Png;
    image.width = kSampleWidth;
    image.height = kSampleHeight;
    if (image.codec == ImageCodec::Jpeg)
        image.bytes = {std::byte{0xFF}, std::byte{0xD8}, std::byte{0x01}, std::byte{0xFF},
                       std::byte{0xD9}};
    else
        for (int b : {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0, 0})
            image.bytes.push_back(std::byte(b));
    view.image = image;

    LabelMap map{kSampleWidth, kSampleHeight, {}};
    for (uint32_t y = 0; y < kSampleHeight; ++y)
        for (uint32_t x = 0; x < kSampleWidth; ++x) map.ids.push_back((y / 12) * 2 + x / 16);
    view.labelMap = map;

    std::vector<SuperpixelRecord> superpixels;
    std::vector<uint8_t> labels;
    std::vector<DepthSample> samples;
    WarpMeshes meshes;
    DepthMeshes depth;
    depth.cellSize = 8.0f;
    std::vector<LikelihoodTerm> terms;
    for (uint32_t s = 0; s < 4; ++s) {
        SuperpixelRecord r{};
        r.id = s;
        r.x0 = int32_t(s % 2) * 16;
        r.y0 = int32_t(s / 2) * 12;
        r.x1 = r.x0 + 16;
        r.y1 = r.y0 + 12;
        r.pixelCount = 16 * 12;
        r.flags = s == 3 ? kSuperpixelSky : kSuperpixelHasPlane;
        r.realSamples = 2;
        r.syntheticSamples = s;
        r.targetViewsEvaluated = kSampleViews - 1;
        r.fplanDepth = 2.0f + float(s);
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 3; ++k) {
                r.fplanQuad[c][k] = float(c + k) * 0.5f;
                r.planQuad[c][k] = float(c - k) * 0.25f;
            }
        r.planPlane = {0.0f, 0.0f, 1.0f, -2.0f - float(s)};
        r.planInlierRatio = 0.75f;
        for (uint32_t l = 0; l < kLabelCount; ++l)
            r.likelihood[l] = {-1.0f - float(l + s), -2.0f - float(l), -0.5f * float(l + 1)};
        // 1.2: photo-consistency per label; MESH not evaluated (0), as the default bake.
        r.photoError = {uint8_t(1 + s), uint8_t(20 + s), uint8_t(255 - s), kPhotoErrorUnknown};
        superpixels.push_back(r);
        labels.push_back(uint8_t(s % kLabelCount));
        for (uint32_t k = 0; k < 3; ++k) {
            const bool synthetic = k == 2;
            samples.push_back({float(r.x0) + 1.5f * float(k + 1), float(r.y0) + 2.0f,
                               r.fplanDepth + 0.01f * float(k), s,
                               synthetic ? kDepthSampleSynthetic : 0u, 0,
                               synthetic ? kNoPointId : uint64_t{100 * v + 10 * s + k}});
        }
        // A 3x3-vertex grid over the block: 9 vertices, 8 triangles.
        const auto first = uint32_t(meshes.vertices.size());
        const auto firstTriangle = uint32_t(meshes.triangles.size());
        for (int gy = 0; gy < 3; ++gy)
            for (int gx = 0; gx < 3; ++gx)
                meshes.vertices.push_back({float(r.x0) + 7.9f * float(gx) + 0.1f * float(v),
                                           float(r.y0) + 5.7f * float(gy)});
        for (uint32_t gy = 0; gy < 2; ++gy)
            for (uint32_t gx = 0; gx < 2; ++gx) {
                const uint32_t a = first + gy * 3 + gx;
                meshes.triangles.push_back({a, a + 1, a + 4});
                meshes.triangles.push_back({a, a + 4, a + 3});
            }
        meshes.ranges.push_back({s, first, 9, firstTriangle, 8});
        // MESH grids on the odd superpixels: 2x2 cells of 8 pixels, 9 depths.
        if (s % 2 == 1) {
            depth.meshes.push_back({s, r.x0, r.y0, 2, 2, uint32_t(depth.depths.size())});
            for (int k = 0; k < 9; ++k) depth.depths.push_back(r.fplanDepth + 0.05f * float(k));
        }
        for (uint32_t t = 0; t < kSampleViews; ++t)
            if (t != v)
                terms.push_back({s, t, {-1.0f, -2.0f, -3.0f, -4.0f}, {-0.5f * float(s), -1.5f, -2.5f, -3.5f}});
    }
    view.superpixels = superpixels;
    view.labels = labels;
    view.depthSamples = samples;
    view.warpMeshes = meshes;
    view.likelihoodTerms = terms;
    view.depthMeshes = depth;
    return view;
}

// What a 1.2 reader gives of view v of the 1.1 fixture (written from the 1.1 version of
// sampleView): no photo-consistency (the field was reserved, 0).
inline ViewContent sampleView11(uint32_t v) {
    ViewContent view = sampleView(v);
    for (auto& r : *view.superpixels) r.photoError = {};
    return view;
}

// What a 1.2 reader gives of view v of the 1.0 fixture (written from the 1.0 version of
// sampleView): three labels, MESH absent from every record, no depth meshes.
inline ViewContent sampleView10(uint32_t v) {
    ViewContent view = sampleView11(v);
    for (auto& r : *view.superpixels) r.likelihood[3] = {0.0f, 0.0f, -3.4e38f};
    for (size_t s = 0; s < view.labels->size(); ++s) (*view.labels)[s] = uint8_t(s % 3);
    for (auto& t : *view.likelihoodTerms) t.logGeom[3] = t.logPhoto[3] = 0.0f;
    view.depthMeshes.reset();
    return view;
}

inline nlohmann::json sampleMetadata() {
    return {{"baker_version", "0.1.0"},
            {"options", {{"superpixels", 4}}},
            {"source", "tests/format/SamplePackage.h"},
            {"test_cameras",
             {{{"name", "test_0"},
               {"width", kSampleWidth},
               {"height", kSampleHeight},
               {"fx", 30.0},
               {"fy", 30.0},
               {"cx", 16.0},
               {"cy", 12.0},
               {"rotation", {1.0, 0.0, 0.0, 0.0}},
               {"translation", {0.1, 0.0, 0.0}},
               {"image", "gt/images/test_0.png"}}}}};
}

inline LabelStatistics sampleStatistics() {
    LabelStatistics stats;
    for (uint32_t v = 0; v < kSampleViews; ++v) stats.push_back({v, {1, 1, 1, 1}});
    return stats;
}

inline PackageWriter sampleWriter() {
    PackageWriter writer;
    writer.setMetadata(sampleMetadata());
    for (uint32_t v = 0; v < kSampleViews; ++v) writer.addView(sampleView(v));
    writer.setLabelStatistics(sampleStatistics());
    return writer;
}

}  // namespace tessera::format::testing

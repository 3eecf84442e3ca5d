#include "stages/Geometry.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tessera::baker {

namespace {

double median(std::vector<double> values) {
    if (values.empty()) return std::nan("");
    const size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1) return upper;
    return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
}

// The quad's corner depths stay within a sane range of the superpixel's depth.
bool quadIsSane(const ibr::Camera& camera, const ibr::Quad& quad, double depth, double maxRatio) {
    for (const auto& c : quad.corners) {
        const double z = camera.depthOf(c);
        if (!std::isfinite(z) || z <= 0 || z > depth * maxRatio || z < depth / maxRatio)
            return false;
    }
    return true;
}

void buildOne(const ibr::Camera& camera, const cv::Mat& labels, int id, const Superpixel& sp,
              SuperpixelSamples& samples, SuperpixelGeometry& geometry,
              const GeometryOptions& options) {
    const ibr::PixelBox box = ibr::PixelBox::fromPixels(sp.x0, sp.y0, sp.x1 - 1, sp.y1 - 1);
    // Mesh first: it needs only the mask.
    auto mesh = ibr::buildWarpMesh(
        [&](int x, int y) { return labels.at<int32_t>(y, x) == id; }, sp.x0, sp.y0, sp.x1 - 1,
        sp.y1 - 1, options.warpCellSize);
    if (mesh) geometry.mesh = std::move(mesh).value();

    if (samples.samples.empty()) return;
    geometry.hasDepth = true;
    geometry.syntheticDepth = samples.realCount == 0;
    std::vector<double> depths;
    for (const auto& s : samples.samples) depths.push_back(s.depth);
    geometry.fplanDepth = median(depths);
    auto fronto = ibr::backProjectBoxFronto(camera, box, geometry.fplanDepth);
    if (!fronto) {
        geometry.hasDepth = false;
        return;
    }
    geometry.fplanQuad = *fronto;

    // PLAN from the real points only: synthetic depth says nothing about orientation.
    if (samples.realCount > 0) {
        std::vector<Eigen::Vector3d> real(samples.world.begin(),
                                          samples.world.begin() + samples.realCount);
        auto fit = ibr::fitPlaneRansac(camera, real, options.ransac);
        if (fit && !ibr::isGrazing(fit->plane, camera, box.centre(), options.maxGrazingAngleDegrees)) {
            auto quad = ibr::backProjectBox(camera, box, fit->plane);
            if (quad && quadIsSane(camera, *quad, geometry.fplanDepth, options.maxQuadDepthRatio)) {
                geometry.hasPlane = true;
                geometry.plane = fit->plane;
                geometry.planQuad = *quad;
                geometry.inlierRatio = fit->inlierRatio;
            }
        }
    }

    // MESH from the real points only, and only where there are enough of them: per-pixel
    // depth where the reconstruction supports it (synthetic depth is one value per source).
    if (options.meshEnabled && samples.realCount >= options.depthMesh.minSamples) {
        std::vector<Eigen::Vector2d> pixels;
        std::vector<double> realDepths;
        for (int k = 0; k < samples.realCount; ++k) {
            pixels.push_back(samples.samples[static_cast<size_t>(k)].pixel);
            realDepths.push_back(samples.samples[static_cast<size_t>(k)].depth);
        }
        geometry.depthGrid = ibr::fitDepthGrid(sp.x0, sp.y0, sp.x1, sp.y1, pixels, realDepths, options.depthMesh);
    }

    if (!geometry.mesh.triangles.empty()) {
        std::vector<Eigen::Vector2d> sources;
        std::vector<double> weights;
        for (const auto& s : samples.samples) {
            sources.push_back(s.pixel);
            weights.push_back(s.synthetic ? options.syntheticSampleWeight : 1.0);
        }
        auto warp = ibr::WarpSystem::build(geometry.mesh, sources, weights, options.warp);
        if (warp) geometry.warp.emplace(std::move(warp).value());
    }
}

}  // namespace

Result<ViewGeometry> buildGeometry(const ibr::Camera& camera, const SuperpixelResult& superpixels,
                                   const DepthSampleResult& real,
                                   const DepthSynthesisResult& synthetic,
                                   const GeometryOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const size_t n = superpixels.superpixels.size();
    if (real.samples.size() != n || synthetic.synthetic.size() != n)
        return makeError("geometry: sample lists ({}, {}) do not match {} superpixels",
                         real.samples.size(), synthetic.synthetic.size(), n);
    ViewGeometry out;
    out.samples.resize(n);
    out.superpixels.resize(n);
    tbb::parallel_for(size_t{0}, n, [&](size_t i) {
        SuperpixelSamples& s = out.samples[i];
        for (const auto& sample : real.samples[i]) s.samples.push_back(sample);
        s.realCount = static_cast<int>(s.samples.size());
        for (const auto& sample : synthetic.synthetic[i]) s.samples.push_back(sample);
        for (const auto& sample : s.samples) s.world.push_back(camera.unproject(sample.pixel, sample.depth));
        out.superpixels[i].sky = synthetic.status[i] == SynthesisStatus::Sky;
        buildOne(camera, superpixels.labels, static_cast<int>(i), superpixels.superpixels[i], s,
                 out.superpixels[i], options);
    });
    for (const auto& g : out.superpixels) {
        out.planes += g.hasPlane;
        out.warps += g.warp.has_value();
        out.depthGrids += g.depthGrid.has_value();
        out.withoutDepth += !g.hasDepth;
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace tessera::baker

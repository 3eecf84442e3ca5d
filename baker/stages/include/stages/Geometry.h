#pragma once
// Stage 5 of the bake: the rendering methods of every superpixel of one view (paper
// section 4): FPLAN (fronto-parallel quad at the median sample depth), PLAN (RANSAC plane
// of the real points, as a quad), SWARP (a triangle mesh and its factored warp system), and
// MESH (a grid of per-pixel depths fitted to the real points, ibr/DepthMesh.h).
// The maths is engine/ibr's, so the runtime draws exactly what the baker scores.

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "stages/DepthSamples.h"
#include "stages/DepthSynthesis.h"
#include "stages/Superpixels.h"
#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/DepthMesh.h"
#include "tessera/ibr/Plane.h"
#include "tessera/ibr/Quad.h"
#include "tessera/ibr/Warp.h"

namespace tessera::baker {

struct GeometryOptions {
    ibr::PlaneRansacOptions ransac;     // PLAN fit (min points, inliers, threshold, seed)
    double maxGrazingAngleDegrees = 80; // PLAN rejected beyond this viewing angle
    // PLAN rejected when its quad's depth range exceeds this multiple of the median depth
    // (a nearly grazing quad that passed the angle test but would still explode).
    double maxQuadDepthRatio = 4.0;
    double warpCellSize = 12;           // SWARP grid cell, pixels
    double syntheticSampleWeight = 0.5; // synthetic samples count less in the warp
    ibr::WarpOptions warp;
    bool meshEnabled = true;            // MESH: per-pixel depth grids from the real samples
    ibr::DepthGridOptions depthMesh;
};

// A superpixel's depth samples in one list (real first, then synthetic), with world points.
struct SuperpixelSamples {
    std::vector<DepthSample> samples;
    std::vector<Eigen::Vector3d> world;
    int realCount = 0;
};

struct SuperpixelGeometry {
    bool hasDepth = false;            // any sample: FPLAN and SWARP are defined
    bool syntheticDepth = false;      // no real sample: depth came from synthesis
    bool sky = false;
    double fplanDepth = 0;            // median camera depth of all samples
    ibr::Quad fplanQuad;
    bool hasPlane = false;
    ibr::Plane plane;
    ibr::Quad planQuad;
    double inlierRatio = 0;
    ibr::WarpMesh mesh;
    std::optional<ibr::WarpSystem> warp;
    std::optional<ibr::DepthGrid> depthGrid;  // MESH
};

struct ViewGeometry {
    std::vector<SuperpixelSamples> samples;
    std::vector<SuperpixelGeometry> superpixels;
    int planes = 0, warps = 0, depthGrids = 0, withoutDepth = 0;
    double seconds = 0;
};

// Builds every superpixel's FPLAN, PLAN and SWARP data. Superpixels without any depth keep
// hasDepth = false (they are drawn by nobody). Deterministic; parallel over superpixels.
Result<ViewGeometry> buildGeometry(const ibr::Camera& camera, const SuperpixelResult& superpixels,
                                   const DepthSampleResult& real,
                                   const DepthSynthesisResult& synthetic,
                                   const GeometryOptions& options);

}  // namespace tessera::baker

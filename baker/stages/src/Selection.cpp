#include "stages/Selection.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "tessera/core/Progress.h"
#include "tessera/ibr/DepthMesh.h"
#include "tessera/ibr/Quad.h"
#include "tessera/ibr/WarpPlausibility.h"

namespace tessera::baker {

namespace {

constexpr int kMaxPixelsPerSuperpixel = 400;  // evaluated pixels (a deterministic stride)
constexpr double kFailedGeometricErrorPx = 100;

// The pixels of every superpixel, in raster order (compressed rows).
struct PixelLists {
    std::vector<int> offsets;             // superpixel s: [offsets[s], offsets[s+1])
    std::vector<Eigen::Vector2i> pixels;  // integer pixel indices
};

PixelLists buildPixelLists(const SuperpixelResult& sp) {
    PixelLists lists;
    const int n = sp.count();
    lists.offsets.assign(static_cast<size_t>(n) + 1, 0);
    const cv::Mat& labels = sp.labels;
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x) ++lists.offsets[static_cast<size_t>(labels.at<int32_t>(y, x)) + 1];
    std::partial_sum(lists.offsets.begin(), lists.offsets.end(), lists.offsets.begin());
    lists.pixels.resize(static_cast<size_t>(lists.offsets.back()));
    std::vector<int> cursor(lists.offsets.begin(), lists.offsets.end() - 1);
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            lists.pixels[static_cast<size_t>(cursor[static_cast<size_t>(labels.at<int32_t>(y, x))]++)] =
                Eigen::Vector2i(x, y);
    return lists;
}

// Bilinear colour of a BGR8 image at a continuous pixel position (COLMAP convention),
// in [0, 1]; nothing outside the image.
std::optional<Eigen::Vector3f> sampleColour(const cv::Mat& image, const Eigen::Vector2d& q) {
    if (!(q.x() >= 0 && q.y() >= 0 && q.x() < image.cols && q.y() < image.rows)) return std::nullopt;
    const double fx = q.x() - 0.5, fy = q.y() - 0.5;
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const float ax = static_cast<float>(fx - x0), ay = static_cast<float>(fy - y0);
    const int xa = std::clamp(x0, 0, image.cols - 1), xb = std::clamp(x0 + 1, 0, image.cols - 1);
    const int ya = std::clamp(y0, 0, image.rows - 1), yb = std::clamp(y0 + 1, 0, image.rows - 1);
    auto px = [&](int x, int y) {
        const cv::Vec3b& c = image.at<cv::Vec3b>(y, x);
        return Eigen::Vector3f(c[0], c[1], c[2]);
    };
    const Eigen::Vector3f top = (1 - ax) * px(xa, ya) + ax * px(xb, ya);
    const Eigen::Vector3f bottom = (1 - ax) * px(xa, yb) + ax * px(xb, yb);
    return ((1 - ay) * top + ay * bottom) / 255.0f;
}

Eigen::Vector3f pixelColour(const cv::Mat& image, const Eigen::Vector2i& p) {
    const cv::Vec3b& c = image.at<cv::Vec3b>(p.y(), p.x());
    return Eigen::Vector3f(c[0], c[1], c[2]) / 255.0f;
}

const cv::Mat& imageOf(const SelectionInput& input) {
    return input.image ? *input.image : input.view->image;
}

int strideOf(int count) {
    return std::max(1, (count + kMaxPixelsPerSuperpixel - 1) / kMaxPixelsPerSuperpixel);
}

// The 3D point of a superpixel's pixel: on its PLAN plane when it has one (the better
// surface estimate), else on its fronto-parallel plane.
Eigen::Vector3d pointOnSurface(const ibr::Camera& camera, const SuperpixelGeometry& g,
                               const Eigen::Vector2d& pixel) {
    if (g.hasPlane) {
        auto hit = ibr::intersectPixelRay(camera, pixel, g.plane);
        if (hit) {
            const double z = camera.depthOf(*hit);
            if (z > 0.5 * g.fplanDepth && z < 2 * g.fplanDepth) return *hit;
        }
    }
    return camera.unproject(pixel, g.fplanDepth);
}

// Each view's approximate depth map: every pixel gets its superpixel's surface depth
// (0 where the superpixel has no depth). What a view sees in front of a re-rendered
// superpixel is an occluder.
cv::Mat depthMapOf(const SelectionInput& view) {
    const cv::Mat& labels = view.superpixels->labels;
    cv::Mat depth(labels.size(), CV_32F, cv::Scalar(0));
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x) {
            const auto& g = view.geometry->superpixels[static_cast<size_t>(labels.at<int32_t>(y, x))];
            if (!g.hasDepth) continue;
            const Eigen::Vector3d p = pointOnSurface(view.view->camera, g, Eigen::Vector2d(x + 0.5, y + 0.5));
            depth.at<float>(y, x) = static_cast<float>(view.view->camera.depthOf(p));
        }
    return depth;
}

struct Evaluator {
    std::span<const SelectionInput> views;
    const PixelLists& sourcePixels;               // of the view being decided
    std::span<const cv::Mat* const> depthMaps;    // of it and the views it is scored against
    const SelectionOptions& options;

    // Is superpixel s of view j (without real points) visible in view i? Its centre at its
    // depth must land in i and not lie behind what i sees there.
    bool visibleByDepth(int j, int s, int i) const {
        const auto& vj = views[static_cast<size_t>(j)];
        const auto& vi = views[static_cast<size_t>(i)];
        const auto& g = vj.geometry->superpixels[static_cast<size_t>(s)];
        const Eigen::Vector3d centre = vj.view->camera.unproject(
            vj.superpixels->superpixels[static_cast<size_t>(s)].centroid, g.fplanDepth);
        auto q = vi.view->camera.project(centre);
        if (!q || !vi.view->camera.inImage(*q)) return false;
        const int id = vi.superpixels->labels.at<int32_t>(static_cast<int>(q->y()), static_cast<int>(q->x()));
        const auto& there = vi.geometry->superpixels[static_cast<size_t>(id)];
        if (!there.hasDepth) return true;
        return vi.view->camera.depthOf(centre) <= options.occlusionTolerance * there.fplanDepth;
    }

    // Which of a superpixel's surface points view i sees: in its image, and not behind
    // what it sees there (by more than the occlusion tolerance).
    std::vector<char> visibility(int i, const std::vector<Eigen::Vector3d>& points) const {
        const ibr::Camera& camera = views[static_cast<size_t>(i)].view->camera;
        const cv::Mat& depth = *depthMaps[static_cast<size_t>(i)];
        std::vector<char> visible(points.size(), 0);
        for (size_t k = 0; k < points.size(); ++k) {
            auto q = camera.project(points[k]);
            if (!q || !camera.inImage(*q)) continue;
            const float there = depth.at<float>(static_cast<int>(q->y()), static_cast<int>(q->x()));
            visible[k] = there <= 0 || camera.depthOf(points[k]) <= options.occlusionTolerance * there;
        }
        return visible;
    }

    std::vector<int> targetsOf(int j, int s, const std::vector<int>& neighbours) const {
        const auto& samples = views[static_cast<size_t>(j)].geometry->samples[static_cast<size_t>(s)];
        std::vector<int> targets;
        if (samples.realCount > 0) {
            // The neighbours that observe one of its real points.
            for (int i : neighbours) {
                const std::vector<uint64_t>& ids = *views[static_cast<size_t>(i)].pointIds;
                for (int k = 0; k < samples.realCount; ++k)
                    if (std::binary_search(ids.begin(), ids.end(), samples.samples[static_cast<size_t>(k)].pointId)) {
                        targets.push_back(i);
                        break;
                    }
            }
        } else {
            for (int i : neighbours)
                if (visibleByDepth(j, s, i)) targets.push_back(i);
        }
        return targets;
    }

    // Photometric MSE and geometric errors of one mapping of s from view j into view i.
    template <class MapPixel, class MapSample>
    ViewEvidence evaluate(int j, int s, int i, Label label, const std::vector<char>& visible,
                          MapPixel mapPixel, MapSample mapSample) const {
        const auto& vj = views[static_cast<size_t>(j)];
        const auto& vi = views[static_cast<size_t>(i)];
        const PixelLists& lists = sourcePixels;
        const int begin = lists.offsets[static_cast<size_t>(s)], end = lists.offsets[static_cast<size_t>(s) + 1];
        const int stride = strideOf(end - begin);
        double sum = 0;
        int used = 0;
        // Per-thread scratch: evaluate runs once per superpixel, target and label, and the
        // bake's worker threads each run one call at a time.
        thread_local std::vector<double> inside, errors;
        inside.clear();
        errors.clear();
        for (int k = begin, e = 0; k < end; k += stride, ++e) {
            if (!visible[static_cast<size_t>(e)]) continue;  // occluded in the target view
            const Eigen::Vector2i& p = lists.pixels[static_cast<size_t>(k)];
            const Eigen::Vector2d source(p.x() + 0.5, p.y() + 0.5);
            auto q = mapPixel(e, source);
            std::optional<Eigen::Vector3f> target;
            if (q) target = sampleColour(imageOf(vi), *q);
            if (target) {
                const double e2 = (pixelColour(imageOf(vj), p) - *target).squaredNorm() / 3.0;
                sum += e2;
                inside.push_back(e2);
            } else {
                sum += options.outsidePenalty;
            }
            ++used;
        }
        ViewEvidence evidence;
        if (!inside.empty()) {
            auto mid = inside.begin() + static_cast<std::ptrdiff_t>(inside.size() / 2);
            std::nth_element(inside.begin(), mid, inside.end());
            evidence.visibleMse = *mid;
        }
        evidence.logPhoto = logPhotometric(used ? sum / used : options.outsidePenalty, label,
                                           options.likelihood);
        const auto& samples = vj.geometry->samples[static_cast<size_t>(s)];
        for (int k = 0; k < samples.realCount; ++k) {
            auto truth = vi.view->camera.project(samples.world[static_cast<size_t>(k)]);
            if (!truth) continue;
            auto mapped = mapSample(k);
            errors.push_back(mapped ? (*mapped - *truth).norm() : kFailedGeometricErrorPx);
        }
        evidence.logGeom = logGeometric(errors, static_cast<size_t>(samples.realCount),
                                        options.likelihood.sigmaGeom);
        return evidence;
    }

    ViewEvidence failed(int j, int s, Label label) const {
        const auto& samples = views[static_cast<size_t>(j)].geometry->samples[static_cast<size_t>(s)];
        std::vector<double> errors(static_cast<size_t>(samples.realCount), kFailedGeometricErrorPx);
        return ViewEvidence{logGeometric(errors, errors.size(), options.likelihood.sigmaGeom),
                            logPhotometric(options.outsidePenalty, label, options.likelihood)};
    }

    ViewEvidence planar(int j, int s, int i, Label label, const ibr::Plane& plane,
                        const std::vector<char>& visible) const {
        const auto& vj = views[static_cast<size_t>(j)];
        auto h = ibr::planeHomography(vj.view->camera, views[static_cast<size_t>(i)].view->camera, plane);
        if (!h) return failed(j, s, label);
        const auto& samples = vj.geometry->samples[static_cast<size_t>(s)];
        return evaluate(
            j, s, i, label, visible,
            [&](int, const Eigen::Vector2d& p) { return ibr::applyHomography(*h, p); },
            [&](int k) { return ibr::applyHomography(*h, samples.samples[static_cast<size_t>(k)].pixel); });
    }

    ViewEvidence warped(int j, int s, int i, const std::vector<ibr::MeshLocation>& pixelLocations,
                        const std::vector<char>& visible) const {
        const auto& vj = views[static_cast<size_t>(j)];
        const auto& g = vj.geometry->superpixels[static_cast<size_t>(s)];
        const auto& samples = vj.geometry->samples[static_cast<size_t>(s)];
        const ibr::Camera& target = views[static_cast<size_t>(i)].view->camera;
        std::vector<Eigen::Vector2d> targets;
        for (const auto& w : samples.world) {
            auto q = target.project(w);
            if (!q) return failed(j, s, Label::SWarp);
            targets.push_back(*q);
        }
        auto solved = g.warp->solve(targets);
        if (!solved) return failed(j, s, Label::SWarp);
        // As the runtime draws it: an implausible warp becomes the fronto-parallel mesh
        // (ibr/WarpPlausibility.h), so the selection scores what will be seen.
        const std::vector<Eigen::Vector2d> v =
            ibr::plausibleWarp(g.mesh.triangles, g.mesh.vertices, vj.view->camera, g.fplanDepth,
                               target, std::move(*solved));
        const auto& tris = g.mesh.triangles;
        auto through = [&](const ibr::MeshLocation& loc) {
            const auto& t = tris[loc.triangle];
            return std::optional<Eigen::Vector2d>(loc.barycentric[0] * v[t[0]] + loc.barycentric[1] * v[t[1]] +
                                                  loc.barycentric[2] * v[t[2]]);
        };
        return evaluate(
            j, s, i, Label::SWarp, visible,
            [&](int e, const Eigen::Vector2d&) { return through(pixelLocations[static_cast<size_t>(e)]); },
            [&](int k) { return through(g.warp->sampleLocation(static_cast<size_t>(k))); });
    }

    // MESH: each pixel on the drawn surface of its depth grid, projected into view i.
    ViewEvidence meshed(int j, int s, int i, const std::vector<char>& visible) const {
        const auto& vj = views[static_cast<size_t>(j)];
        const ibr::DepthGrid& grid = *vj.geometry->superpixels[static_cast<size_t>(s)].depthGrid;
        const auto& samples = vj.geometry->samples[static_cast<size_t>(s)];
        const ibr::Camera& source = vj.view->camera;
        const ibr::Camera& target = views[static_cast<size_t>(i)].view->camera;
        auto through = [&](const Eigen::Vector2d& p) { return target.project(ibr::pointAt(source, grid, p)); };
        return evaluate(
            j, s, i, Label::Mesh, visible, [&](int, const Eigen::Vector2d& p) { return through(p); },
            [&](int k) { return through(samples.samples[static_cast<size_t>(k)].pixel); });
    }

    void decide(int j, int s, const std::vector<int>& neighbours, SuperpixelDecision& decision,
                std::vector<TargetTerms>& terms) const {
        const auto& vj = views[static_cast<size_t>(j)];
        const auto& g = vj.geometry->superpixels[static_cast<size_t>(s)];
        LabelPosterior posterior(options.likelihood);
        if (!g.hasPlane) posterior.markImpossible(Label::Plan);
        if (!g.warp) posterior.markImpossible(Label::SWarp);
        // A label with prior 0 cannot be chosen: MESH is then not scored at all (the default
        // bake saves its projections; its grids are still baked for mesh mode and the editor).
        const bool scoreMesh = g.depthGrid && options.likelihood.prior[labelIndex(Label::Mesh)] > 0;
        if (!scoreMesh) posterior.markImpossible(Label::Mesh);
        std::array<std::vector<double>, kLabelCount> visibleMse;
        if (g.hasDepth) {
            // Per evaluated pixel, the same for every target: where it lies in the source
            // mesh, and its 3D point on the superpixel's best plane (for occlusion tests).
            std::vector<ibr::MeshLocation> locations;
            std::vector<Eigen::Vector3d> reference;
            const PixelLists& lists = sourcePixels;
            const int begin = lists.offsets[static_cast<size_t>(s)], end = lists.offsets[static_cast<size_t>(s) + 1];
            const ibr::Plane fronto = ibr::frontoParallelPlane(vj.view->camera, g.fplanDepth);
            for (int k = begin; k < end; k += strideOf(end - begin)) {
                const Eigen::Vector2i& p = lists.pixels[static_cast<size_t>(k)];
                const Eigen::Vector2d centre(p.x() + 0.5, p.y() + 0.5);
                if (g.warp) locations.push_back(ibr::locateInMesh(g.mesh, centre));
                reference.push_back(pointOnSurface(vj.view->camera, g, centre));
            }
            for (int i : targetsOf(j, s, neighbours)) {
                const std::vector<char> visible = visibility(i, reference);
                size_t visibleCount = 0;
                for (char v : visible) visibleCount += v != 0;
                // Mostly hidden or out of frame there: that view says nothing about s.
                if (static_cast<double>(visibleCount) < options.minVisibleFraction * static_cast<double>(visible.size()))
                    continue;
                TargetTerms t;
                t.superpixel = static_cast<uint32_t>(s);
                t.targetView = static_cast<uint32_t>(i);
                std::array<ViewEvidence, kLabelCount> evidence{};
                evidence[0] = planar(j, s, i, Label::FPlan, fronto, visible);
                if (g.hasPlane) evidence[1] = planar(j, s, i, Label::Plan, g.plane, visible);
                if (g.warp) evidence[2] = warped(j, s, i, locations, visible);
                if (scoreMesh) evidence[3] = meshed(j, s, i, visible);
                for (Label l : kAllLabels) {
                    const int li = labelIndex(l);
                    if ((l == Label::Plan && !g.hasPlane) || (l == Label::SWarp && !g.warp) ||
                        (l == Label::Mesh && !scoreMesh))
                        continue;
                    posterior.add(l, evidence[static_cast<size_t>(li)]);
                    if (evidence[static_cast<size_t>(li)].visibleMse >= 0)
                        visibleMse[static_cast<size_t>(li)].push_back(evidence[static_cast<size_t>(li)].visibleMse);
                    t.logGeom[static_cast<size_t>(li)] = static_cast<float>(evidence[static_cast<size_t>(li)].logGeom);
                    t.logPhoto[static_cast<size_t>(li)] = static_cast<float>(evidence[static_cast<size_t>(li)].logPhoto);
                }
                terms.push_back(t);
                ++decision.targets;
            }
        }
        decision.label = posterior.best();
        for (Label l : kAllLabels) {
            const auto li = static_cast<size_t>(labelIndex(l));
            decision.logGeom[li] = posterior.logGeom(l);
            decision.logPhoto[li] = posterior.logPhoto(l);
            decision.logPosterior[li] = posterior.logPosterior(l);
            std::vector<double>& m = visibleMse[li];
            if (!m.empty()) {
                // The median target (the lower one of an even count): one occluder or
                // reflection in a single target does not make a surface look wrong.
                auto mid = m.begin() + static_cast<std::ptrdiff_t>((m.size() - 1) / 2);
                std::nth_element(m.begin(), mid, m.end());
                decision.photoError[li] = std::sqrt(*mid);
            }
        }
    }
};

}  // namespace

cv::Mat surfaceDepthMap(const SelectionInput& view) {
    return depthMapOf(view);
}

Result<LabelSelector> LabelSelector::create(std::span<const SelectionInput> views, const SelectionOptions& options) {
    if (options.likelihood.sigmaGeom <= 0 || options.likelihood.sigmaPhoto <= 0 ||
        options.likelihood.sigmaPhotoPlanar <= 0)
        return makeError("selection: sigmas must be positive");
    LabelSelector selector;
    selector.m_options = options;
    std::vector<Eigen::Vector3d> centres;
    for (const auto& v : views) centres.push_back(v.view->camera.centre());
    selector.m_neighbours = nearestViews(centres, options.neighbours);
    return selector;
}

ViewSelection LabelSelector::select(size_t j, std::span<const SelectionInput> views,
                                    std::span<const cv::Mat* const> depthMaps) const {
    const PixelLists lists = buildPixelLists(*views[j].superpixels);
    const Evaluator evaluator{views, lists, depthMaps, m_options};
    ViewSelection out;
    const int n = views[j].superpixels->count();
    std::vector<std::vector<TargetTerms>> terms(static_cast<size_t>(n));
    out.decisions.resize(static_cast<size_t>(n));
    tbb::parallel_for(0, n, [&](int s) {
        evaluator.decide(static_cast<int>(j), s, m_neighbours[j], out.decisions[static_cast<size_t>(s)],
                         terms[static_cast<size_t>(s)]);
    });
    for (auto& t : terms) out.terms.insert(out.terms.end(), t.begin(), t.end());
    return out;
}

Result<std::vector<ViewSelection>> selectLabels(std::span<const SelectionInput> givenViews,
                                                const SelectionOptions& options,
                                                std::span<const size_t> which) {
    // The point ids of the views given without them, from their observations.
    std::vector<SelectionInput> views(givenViews.begin(), givenViews.end());
    std::vector<std::vector<uint64_t>> pointIds(views.size());
    for (size_t v = 0; v < views.size(); ++v) {
        if (views[v].pointIds) continue;
        TESSERA_TRY(const auto observations, loadObservations(*views[v].view));
        pointIds[v] = sortedPointIds(observations);
        views[v].pointIds = &pointIds[v];
    }
    TESSERA_TRY(LabelSelector selector, LabelSelector::create(views, options));
    std::vector<size_t> all;
    if (which.empty()) {
        for (size_t v = 0; v < views.size(); ++v) all.push_back(v);
        which = all;
    }
    // Depth maps of the listed views and of the views they are scored against.
    std::vector<char> scored(views.size(), 0);
    for (size_t j : which) {
        scored[j] = 1;
        for (int i : selector.neighboursOf(j)) scored[static_cast<size_t>(i)] = 1;
    }
    for (size_t v = 0; v < views.size(); ++v)
        if (scored[v] && (!views[v].superpixels || !views[v].geometry))
            return makeError("selection: view {} ({}) is needed but was not computed", v, views[v].view->name);
    std::vector<cv::Mat> depthMaps(views.size());
    tbb::parallel_for(size_t{0}, views.size(), [&](size_t v) {
        if (scored[v]) depthMaps[v] = surfaceDepthMap(views[v]);
    });
    std::vector<const cv::Mat*> depthPointers;
    for (const auto& d : depthMaps) depthPointers.push_back(&d);

    std::vector<ViewSelection> out(views.size());
    Progress progress("selection", which.size(), "views");
    for (size_t j : which) {
        out[j] = selector.select(j, views, depthPointers);
        progress.advance();
    }
    return out;
}

}  // namespace tessera::baker

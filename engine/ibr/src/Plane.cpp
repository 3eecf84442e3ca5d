#include "tessera/ibr/Plane.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace tessera::ibr {
namespace {

bool finite(const Eigen::Vector3d& p) {
    return p.allFinite();
}

double median(std::vector<double> values) {
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid),
                     values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1) return upper;
    const double lower =
        *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
    return 0.5 * (lower + upper);
}

// Plane through three points, or nothing when they are (near-)collinear.
std::optional<Plane> planeThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double scale = (b - a).norm() * (c - a).norm();
    if (!(n.norm() > 1e-9 * scale) || scale <= 0) return std::nullopt;
    Plane p;
    p.normal = n.normalized();
    p.d = -p.normal.dot(a);
    return p;
}

}  // namespace

Plane Plane::orientedTowards(const Eigen::Vector3d& point) const {
    if (signedDistance(point) >= 0) return *this;
    return Plane{-normal, -d};
}

std::optional<Plane> fitPlaneLeastSquares(std::span<const Eigen::Vector3d> points) {
    if (points.size() < 3) return std::nullopt;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) {
        if (!finite(p)) return std::nullopt;
        mean += p;
    }
    mean /= static_cast<double>(points.size());
    Eigen::MatrixXd centred(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t i = 0; i < points.size(); ++i)
        centred.row(static_cast<Eigen::Index>(i)) = (points[i] - mean).transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
    const Eigen::Vector3d sv = svd.singularValues();
    // Collinear points: the second singular value vanishes and the normal is undefined.
    if (!(sv(1) > 1e-9 * std::max(sv(0), 1e-300))) return std::nullopt;
    Plane plane;
    plane.normal = svd.matrixV().col(2).normalized();
    plane.d = -plane.normal.dot(mean);
    return plane;
}

Result<PlaneFit> fitPlaneRansac(const Camera& view, std::span<const Eigen::Vector3d> points,
                                const PlaneRansacOptions& options) {
    const int total = static_cast<int>(points.size());
    // Candidates: finite points in front of the camera, then the depth (MAD) filter.
    std::vector<int> candidates;
    std::vector<double> depths(points.size(), 0.0);
    for (int i = 0; i < total; ++i) {
        if (!finite(points[static_cast<std::size_t>(i)])) continue;
        depths[static_cast<std::size_t>(i)] = view.depthOf(points[static_cast<std::size_t>(i)]);
        if (depths[static_cast<std::size_t>(i)] > 0) candidates.push_back(i);
    }
    if (options.madFactor > 0 && candidates.size() >= 3) {
        std::vector<double> d;
        for (int i : candidates) d.push_back(depths[static_cast<std::size_t>(i)]);
        const double med = median(d);
        for (double& v : d) v = std::abs(v - med);
        const double mad = median(d);
        if (mad > 0) {
            const double limit = options.madFactor * 1.4826 * mad;
            std::erase_if(candidates, [&](int i) {
                return std::abs(depths[static_cast<std::size_t>(i)] - med) > limit;
            });
        }
    }
    const int n = static_cast<int>(candidates.size());
    if (n < std::max(3, options.minPoints))
        return makeError("plane fit: {} usable points, at least {} needed", n,
                         std::max(3, options.minPoints));

    auto threshold = [&](int i) {
        return options.relativeThreshold
                   ? options.inlierThreshold * depths[static_cast<std::size_t>(i)]
                   : options.inlierThreshold;
    };
    // Inliers of a plane and the sum of their residuals (ties broken by the smaller sum).
    auto score = [&](const Plane& plane, std::vector<int>& inliers) {
        inliers.clear();
        double sum = 0;
        for (int i : candidates) {
            const double r = std::abs(plane.signedDistance(points[static_cast<std::size_t>(i)]));
            if (r <= threshold(i)) {
                inliers.push_back(i);
                sum += r / std::max(threshold(i), 1e-300);
            }
        }
        return sum;
    };

    std::mt19937 rng(options.seed);
    // rng() % n rather than std::uniform_int_distribution: the latter differs between
    // standard libraries, and the baker's output must not.
    auto pick = [&] {
        return candidates[static_cast<std::size_t>(rng() % static_cast<unsigned>(n))];
    };
    std::optional<Plane> best;
    std::vector<int> bestInliers, inliers;
    double bestSum = 0;
    for (int it = 0; it < options.iterations; ++it) {
        const int a = pick(), b = pick(), c = pick();
        if (a == b || b == c || a == c) continue;
        const auto plane =
            planeThrough(points[static_cast<std::size_t>(a)], points[static_cast<std::size_t>(b)],
                         points[static_cast<std::size_t>(c)]);
        if (!plane) continue;
        const double sum = score(*plane, inliers);
        if (!best || inliers.size() > bestInliers.size() ||
            (inliers.size() == bestInliers.size() && sum < bestSum)) {
            best = plane;
            bestInliers = inliers;
            bestSum = sum;
        }
    }
    if (!best) return makeError("plane fit: all {} sampled triples were degenerate", n);

    // Refit on the inliers, then take the inliers of the refitted plane (once).
    std::vector<Eigen::Vector3d> inlierPoints;
    for (int i : bestInliers) inlierPoints.push_back(points[static_cast<std::size_t>(i)]);
    if (auto refit = fitPlaneLeastSquares(inlierPoints)) {
        std::vector<int> refitInliers;
        score(*refit, refitInliers);
        if (refitInliers.size() >= bestInliers.size()) {
            best = refit;
            bestInliers = std::move(refitInliers);
        }
    }
    const int count = static_cast<int>(bestInliers.size());
    const double ratio = static_cast<double>(count) / total;
    if (count < std::max(3, options.minInliers))
        return makeError("plane fit: {} inliers, at least {} needed", count, options.minInliers);
    if (ratio < options.minInlierRatio)
        return makeError("plane fit: inlier ratio {:.2f} below {:.2f}", ratio,
                         options.minInlierRatio);

    PlaneFit fit;
    fit.plane = best->orientedTowards(view.centre());
    fit.inliers = std::move(bestInliers);
    fit.inlierRatio = ratio;
    double sq = 0;
    for (int i : fit.inliers) {
        const double r = fit.plane.signedDistance(points[static_cast<std::size_t>(i)]);
        sq += r * r;
    }
    fit.rmsResidual = std::sqrt(sq / count);
    return fit;
}

double viewingAngleDegrees(const Plane& plane, const Camera& view, const Eigen::Vector2d& pixel) {
    const double c = std::clamp(std::abs(plane.normal.dot(view.rayDirection(pixel))), 0.0, 1.0);
    return std::acos(c) * 180.0 / std::numbers::pi;
}

bool isGrazing(const Plane& plane, const Camera& view, const Eigen::Vector2d& pixel,
               double maxAngleDegrees) {
    return !(viewingAngleDegrees(plane, view, pixel) <= maxAngleDegrees);
}

}  // namespace tessera::ibr

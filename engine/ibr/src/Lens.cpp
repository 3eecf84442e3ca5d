// Distortion functions of COLMAP's camera models, and their numerical inversion.
#include "tessera/ibr/Lens.h"

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <limits>

namespace tessera::ibr {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

struct ModelInfo {
    LensModel model;
    std::string_view name;
    int coefficients;
};

constexpr std::array<ModelInfo, 11> kModels{{
    {LensModel::SimplePinhole, "SIMPLE_PINHOLE", 0},
    {LensModel::Pinhole, "PINHOLE", 0},
    {LensModel::SimpleRadial, "SIMPLE_RADIAL", 1},
    {LensModel::Radial, "RADIAL", 2},
    {LensModel::OpenCV, "OPENCV", 4},
    {LensModel::OpenCVFisheye, "OPENCV_FISHEYE", 4},
    {LensModel::FullOpenCV, "FULL_OPENCV", 8},
    {LensModel::FOV, "FOV", 1},
    {LensModel::SimpleRadialFisheye, "SIMPLE_RADIAL_FISHEYE", 1},
    {LensModel::RadialFisheye, "RADIAL_FISHEYE", 2},
    {LensModel::ThinPrismFisheye, "THIN_PRISM_FISHEYE", 8},
}};

const ModelInfo& info(LensModel model) {
    const auto index = static_cast<size_t>(model);
    return index < kModels.size() ? kModels[index] : kModels[1];
}

// Equidistant fisheye: a ray at angle theta lands at radius theta (times the polynomial).
Eigen::Vector2d equidistant(const Eigen::Vector2d& uv, double k1, double k2, double k3, double k4) {
    const double r = uv.norm();
    if (r <= kEpsilon) return uv;
    const double theta = std::atan(r);
    const double t2 = theta * theta;
    const double thetaD = theta * (1 + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4))));
    return uv * (thetaD / r);
}

// COLMAP's FOV model (Devernay and Faugeras), with its Taylor expansions near omega = 0 and
// near the centre, where the closed form divides by ~0.
Eigen::Vector2d fovDistort(const Eigen::Vector2d& uv, double omega) {
    const double radius2 = uv.squaredNorm();
    const double omega2 = omega * omega;
    constexpr double kTaylor = 1e-4;
    double factor;
    if (omega2 < kTaylor) {
        factor = (omega2 * radius2) / 3 - omega2 / 12 + 1;
    } else if (radius2 < kTaylor) {
        const double tanHalf = std::tan(omega / 2);
        factor = (-2 * tanHalf * (4 * radius2 * tanHalf * tanHalf - 3)) / (3 * omega);
    } else {
        const double radius = std::sqrt(radius2);
        factor = std::atan(radius * 2 * std::tan(omega / 2)) / (radius * omega);
    }
    return uv * factor;
}

}  // namespace

std::string_view lensModelName(LensModel model) { return info(model).name; }

std::optional<LensModel> lensModelFromName(std::string_view name) {
    for (const ModelInfo& entry : kModels)
        if (entry.name == name) return entry.model;
    return std::nullopt;
}

int lensCoefficientCount(LensModel model) { return info(model).coefficients; }

bool Lens::isPinhole() const {
    if (model == LensModel::SimplePinhole || model == LensModel::Pinhole) return true;
    for (double c : coefficients)
        if (c != 0) return false;
    // The fisheye models map angles, not tangents: without coefficients they still distort.
    return model != LensModel::OpenCVFisheye && model != LensModel::SimpleRadialFisheye &&
           model != LensModel::RadialFisheye && model != LensModel::ThinPrismFisheye && model != LensModel::FOV;
}

Eigen::Vector2d Lens::distort(const Eigen::Vector2d& uv) const {
    if (static_cast<int>(coefficients.size()) != lensCoefficientCount(model)) return uv;
    const double* e = coefficients.data();
    const double u = uv.x();
    const double v = uv.y();
    const double r2 = u * u + v * v;
    switch (model) {
        case LensModel::SimplePinhole:
        case LensModel::Pinhole:
            return uv;
        case LensModel::SimpleRadial:
            return uv * (1 + e[0] * r2);
        case LensModel::Radial:
            return uv * (1 + r2 * (e[0] + e[1] * r2));
        case LensModel::OpenCV: {
            const double radial = r2 * (e[0] + e[1] * r2);
            return {u + u * radial + 2 * e[2] * u * v + e[3] * (r2 + 2 * u * u),
                    v + v * radial + 2 * e[3] * u * v + e[2] * (r2 + 2 * v * v)};
        }
        case LensModel::FullOpenCV: {
            const double r4 = r2 * r2;
            const double r6 = r4 * r2;
            const double radial =
                (1 + e[0] * r2 + e[1] * r4 + e[4] * r6) / (1 + e[5] * r2 + e[6] * r4 + e[7] * r6);
            return {u * radial + 2 * e[2] * u * v + e[3] * (r2 + 2 * u * u),
                    v * radial + 2 * e[3] * u * v + e[2] * (r2 + 2 * v * v)};
        }
        case LensModel::OpenCVFisheye:
            return equidistant(uv, e[0], e[1], e[2], e[3]);
        case LensModel::FOV:
            return fovDistort(uv, e[0]);
        case LensModel::SimpleRadialFisheye:
            return equidistant(uv, e[0], 0, 0, 0);
        case LensModel::RadialFisheye:
            return equidistant(uv, e[0], e[1], 0, 0);
        case LensModel::ThinPrismFisheye: {
            // Equidistant mapping, then radial, tangential and thin-prism terms on it.
            // Coefficients: k1 k2 p1 p2 k3 k4 sx1 sy1.
            const Eigen::Vector2d t = equidistant(uv, 0, 0, 0, 0);
            const double tu = t.x();
            const double tv = t.y();
            const double t2 = tu * tu + tv * tv;
            const double radial = t2 * (e[0] + t2 * (e[1] + t2 * (e[4] + t2 * e[5])));
            return {tu + tu * radial + 2 * e[2] * tu * tv + e[3] * (t2 + 2 * tu * tu) + e[6] * t2,
                    tv + tv * radial + 2 * e[3] * tu * tv + e[2] * (t2 + 2 * tv * tv) + e[7] * t2};
        }
    }
    return uv;
}

std::optional<Eigen::Vector2d> Lens::undistort(const Eigen::Vector2d& target) const {
    if (model == LensModel::SimplePinhole || model == LensModel::Pinhole) return target;
    // Newton's method on distort(x) = target with a central-difference Jacobian, started at
    // the distorted position (distortion is small near the centre).
    Eigen::Vector2d x = target;
    constexpr int kMaxIterations = 100;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        const Eigen::Vector2d residual = distort(x) - target;
        if (residual.squaredNorm() < 1e-26) return x;
        const double h = 1e-7 * std::max(1.0, x.norm());
        Eigen::Matrix2d jacobian;
        for (int axis = 0; axis < 2; ++axis) {
            Eigen::Vector2d step = Eigen::Vector2d::Zero();
            step[axis] = h;
            jacobian.col(axis) = (distort(x + step) - distort(x - step)) / (2 * h);
        }
        const double det = jacobian.determinant();
        if (!std::isfinite(det) || std::abs(det) < 1e-12) return std::nullopt;
        x -= jacobian.inverse() * residual;
        if (!x.allFinite()) return std::nullopt;
    }
    const Eigen::Vector2d residual = distort(x) - target;
    if (residual.norm() < 1e-10) return x;
    return std::nullopt;
}

std::optional<LensFrame> undistortedFrame(const Lens& lens, const Intrinsics& photo) {
    const double w = photo.width, h = photo.height;
    auto undistorted = [&](double x, double y) -> std::optional<Eigen::Vector2d> {
        auto n = lens.undistort(Eigen::Vector2d((x - photo.cx) / photo.fx, (y - photo.cy) / photo.fy));
        if (!n) return std::nullopt;
        return Eigen::Vector2d(photo.fx * n->x() + photo.cx, photo.fy * n->y() + photo.cy);
    };
    constexpr double kFar = 1e300;
    double innerLeft = -kFar, innerRight = kFar, innerTop = -kFar, innerBottom = kFar;
    LensFrame frame;
    for (int i = 0; i <= photo.height; ++i) {
        auto l = undistorted(0, i), r = undistorted(w, i);
        if (!l || !r) return std::nullopt;
        innerLeft = std::max(innerLeft, l->x());
        innerRight = std::min(innerRight, r->x());
        frame.outer.extend(*l);
        frame.outer.extend(*r);
    }
    for (int i = 0; i <= photo.width; ++i) {
        auto t = undistorted(i, 0), b = undistorted(i, h);
        if (!t || !b) return std::nullopt;
        innerTop = std::max(innerTop, t->y());
        innerBottom = std::min(innerBottom, b->y());
        frame.outer.extend(*t);
        frame.outer.extend(*b);
    }
    if (!(innerRight > innerLeft && innerBottom > innerTop)) return std::nullopt;
    frame.inner = Eigen::AlignedBox2d(Eigen::Vector2d(innerLeft, innerTop), Eigen::Vector2d(innerRight, innerBottom));
    return frame;
}

}  // namespace tessera::ibr

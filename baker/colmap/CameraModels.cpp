// Distortion functions of COLMAP's camera models (as COLMAP defines them in
// src/colmap/sensor/models.h), and their numerical inversion.
#include "colmap/CameraModels.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace tessera::colmap {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

bool hasSingleFocal(CameraModel model) {
    switch (model) {
        case CameraModel::SimplePinhole:
        case CameraModel::SimpleRadial:
        case CameraModel::Radial:
        case CameraModel::SimpleRadialFisheye:
        case CameraModel::RadialFisheye:
            return true;
        default:
            return false;
    }
}

// Index of the first distortion parameter.
size_t extraOffset(CameraModel model) {
    return hasSingleFocal(model) ? 3 : 4;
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

bool isPinholeModel(CameraModel model) {
    return model == CameraModel::SimplePinhole || model == CameraModel::Pinhole;
}

PinholeIntrinsics pinholeIntrinsics(const Camera& camera) {
    assert(camera.params.size() == static_cast<size_t>(cameraModelParamCount(camera.model)));
    const auto& p = camera.params;
    PinholeIntrinsics k;
    if (hasSingleFocal(camera.model)) {
        k.fx = k.fy = p[0];
        k.cx = p[1];
        k.cy = p[2];
    } else {
        k.fx = p[0];
        k.fy = p[1];
        k.cx = p[2];
        k.cy = p[3];
    }
    k.exact = isPinholeModel(camera.model);
    return k;
}

Eigen::Vector2d distortNormalized(const Camera& camera, const Eigen::Vector2d& uv) {
    assert(camera.params.size() == static_cast<size_t>(cameraModelParamCount(camera.model)));
    const double* e = camera.params.data() + extraOffset(camera.model);
    const double u = uv.x();
    const double v = uv.y();
    const double r2 = u * u + v * v;
    switch (camera.model) {
        case CameraModel::SimplePinhole:
        case CameraModel::Pinhole:
            return uv;
        case CameraModel::SimpleRadial:
            return uv * (1 + e[0] * r2);
        case CameraModel::Radial:
            return uv * (1 + r2 * (e[0] + e[1] * r2));
        case CameraModel::OpenCV: {
            const double radial = r2 * (e[0] + e[1] * r2);
            return {u + u * radial + 2 * e[2] * u * v + e[3] * (r2 + 2 * u * u),
                    v + v * radial + 2 * e[3] * u * v + e[2] * (r2 + 2 * v * v)};
        }
        case CameraModel::FullOpenCV: {
            const double r4 = r2 * r2;
            const double r6 = r4 * r2;
            const double radial =
                (1 + e[0] * r2 + e[1] * r4 + e[4] * r6) / (1 + e[5] * r2 + e[6] * r4 + e[7] * r6);
            return {u * radial + 2 * e[2] * u * v + e[3] * (r2 + 2 * u * u),
                    v * radial + 2 * e[3] * u * v + e[2] * (r2 + 2 * v * v)};
        }
        case CameraModel::OpenCVFisheye:
            return equidistant(uv, e[0], e[1], e[2], e[3]);
        case CameraModel::FOV:
            return fovDistort(uv, e[0]);
        case CameraModel::SimpleRadialFisheye:
            return equidistant(uv, e[0], 0, 0, 0);
        case CameraModel::RadialFisheye:
            return equidistant(uv, e[0], e[1], 0, 0);
        case CameraModel::ThinPrismFisheye: {
            // Equidistant mapping, then radial, tangential and thin-prism terms on it.
            // Parameters: k1 k2 p1 p2 k3 k4 sx1 sy1.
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

Eigen::Vector2d projectNormalized(const Camera& camera, const Eigen::Vector2d& normalized) {
    const PinholeIntrinsics k = pinholeIntrinsics(camera);
    const Eigen::Vector2d d = distortNormalized(camera, normalized);
    return {k.fx * d.x() + k.cx, k.fy * d.y() + k.cy};
}

std::optional<Eigen::Vector2d> projectCameraPoint(const Camera& camera,
                                                  const Eigen::Vector3d& pointInCamera) {
    if (!(pointInCamera.z() > 0)) return std::nullopt;
    return projectNormalized(camera, pointInCamera.head<2>() / pointInCamera.z());
}

std::optional<Eigen::Vector2d> unprojectPixel(const Camera& camera, const Eigen::Vector2d& pixel) {
    const PinholeIntrinsics k = pinholeIntrinsics(camera);
    const Eigen::Vector2d target((pixel.x() - k.cx) / k.fx, (pixel.y() - k.cy) / k.fy);
    if (isPinholeModel(camera.model)) return target;
    // Newton's method on distort(x) = target with a central-difference Jacobian, started at
    // the distorted position (distortion is small near the centre).
    Eigen::Vector2d x = target;
    constexpr int kMaxIterations = 100;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        const Eigen::Vector2d residual = distortNormalized(camera, x) - target;
        if (residual.squaredNorm() < 1e-26) return x;
        const double h = 1e-7 * std::max(1.0, x.norm());
        Eigen::Matrix2d jacobian;
        for (int axis = 0; axis < 2; ++axis) {
            Eigen::Vector2d step = Eigen::Vector2d::Zero();
            step[axis] = h;
            jacobian.col(axis) =
                (distortNormalized(camera, x + step) - distortNormalized(camera, x - step)) /
                (2 * h);
        }
        const double det = jacobian.determinant();
        if (!std::isfinite(det) || std::abs(det) < 1e-12) return std::nullopt;
        x -= jacobian.inverse() * residual;
        if (!x.allFinite()) return std::nullopt;
    }
    const Eigen::Vector2d residual = distortNormalized(camera, x) - target;
    if (residual.norm() < 1e-10) return x;
    return std::nullopt;
}

}  // namespace tessera::colmap

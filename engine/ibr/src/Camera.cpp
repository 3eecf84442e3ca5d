#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

Intrinsics Intrinsics::scaled(int newWidth, int newHeight) const {
    const double sx = static_cast<double>(newWidth) / width;
    const double sy = static_cast<double>(newHeight) / height;
    // Pixel corners scale with the image, so the principal point scales directly.
    return Intrinsics{fx * sx, fy * sy, cx * sx, cy * sy, newWidth, newHeight};
}

Camera::Camera(const Intrinsics& intrinsics, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& translation)
    : m_intrinsics(intrinsics), m_rotation(rotation), m_translation(translation) {}

Camera Camera::fromColmap(const Intrinsics& intrinsics, const Eigen::Quaterniond& q,
                          const Eigen::Vector3d& t) {
    return Camera(intrinsics, q.normalized().toRotationMatrix(), t);
}

Eigen::Matrix3d Camera::K() const {
    Eigen::Matrix3d k;
    k << m_intrinsics.fx, 0, m_intrinsics.cx, 0, m_intrinsics.fy, m_intrinsics.cy, 0, 0, 1;
    return k;
}

Eigen::Matrix3d Camera::Kinv() const {
    Eigen::Matrix3d k;
    k << 1 / m_intrinsics.fx, 0, -m_intrinsics.cx / m_intrinsics.fx, 0, 1 / m_intrinsics.fy,
        -m_intrinsics.cy / m_intrinsics.fy, 0, 0, 1;
    return k;
}

Eigen::Matrix<double, 3, 4> Camera::projectionMatrix() const {
    Eigen::Matrix<double, 3, 4> rt;
    rt.leftCols<3>() = m_rotation;
    rt.col(3) = m_translation;
    return K() * rt;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world) const {
    const Eigen::Vector3d c = toCamera(world);
    if (c.z() <= 1e-9) return std::nullopt;
    return Eigen::Vector2d(m_intrinsics.fx * c.x() / c.z() + m_intrinsics.cx,
                           m_intrinsics.fy * c.y() / c.z() + m_intrinsics.cy);
}

Eigen::Vector3d Camera::unproject(const Eigen::Vector2d& pixel, double depth) const {
    const Eigen::Vector3d c((pixel.x() - m_intrinsics.cx) / m_intrinsics.fx * depth,
                            (pixel.y() - m_intrinsics.cy) / m_intrinsics.fy * depth, depth);
    return toWorld(c);
}

Eigen::Vector3d Camera::rayDirection(const Eigen::Vector2d& pixel) const {
    const Eigen::Vector3d c((pixel.x() - m_intrinsics.cx) / m_intrinsics.fx,
                            (pixel.y() - m_intrinsics.cy) / m_intrinsics.fy, 1.0);
    return (m_rotation.transpose() * c).normalized();
}

}  // namespace tessera::ibr

#pragma once
// Pinhole camera with the COLMAP convention: a world point X maps to camera coordinates
// Xc = R * X + t (x right, y down, z forward), then to pixels u = fx * Xc.x / Xc.z + cx,
// v = fy * Xc.y / Xc.z + cy. As in COLMAP, the top-left corner of the image is (0, 0) and
// the centre of the top-left pixel is (0.5, 0.5). Tessera uses this convention everywhere.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace tessera::ibr {

struct Intrinsics {
    double fx = 1, fy = 1, cx = 0, cy = 0;
    int width = 0, height = 0;

    // Intrinsics of the same camera with the image resized to (newWidth, newHeight).
    Intrinsics scaled(int newWidth, int newHeight) const;
};

class Camera {
public:
    Camera() = default;
    Camera(const Intrinsics& intrinsics, const Eigen::Matrix3d& rotation,
           const Eigen::Vector3d& translation);
    // From a COLMAP pose: quaternion (w, x, y, z) world-to-camera and translation.
    static Camera fromColmap(const Intrinsics& intrinsics, const Eigen::Quaterniond& q,
                             const Eigen::Vector3d& t);

    const Intrinsics& intrinsics() const { return m_intrinsics; }
    const Eigen::Matrix3d& rotation() const { return m_rotation; }       // world -> camera
    const Eigen::Vector3d& translation() const { return m_translation; } // world -> camera
    Eigen::Quaterniond quaternion() const { return Eigen::Quaterniond(m_rotation); }
    Eigen::Vector3d centre() const { return -m_rotation.transpose() * m_translation; }
    // Viewing direction (camera +z) in world coordinates.
    Eigen::Vector3d forward() const { return m_rotation.row(2).transpose(); }
    int width() const { return m_intrinsics.width; }
    int height() const { return m_intrinsics.height; }

    Eigen::Matrix3d K() const;
    Eigen::Matrix3d Kinv() const;
    // 3x4 projection matrix K [R | t].
    Eigen::Matrix<double, 3, 4> projectionMatrix() const;

    Eigen::Vector3d toCamera(const Eigen::Vector3d& world) const {
        return m_rotation * world + m_translation;
    }
    Eigen::Vector3d toWorld(const Eigen::Vector3d& cam) const {
        return m_rotation.transpose() * (cam - m_translation);
    }
    // Pixel position of a world point, or nothing when it is behind the camera.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world) const;
    // Depth (camera z) of a world point.
    double depthOf(const Eigen::Vector3d& world) const { return toCamera(world).z(); }
    // The world point at pixel (u, v) and camera depth z.
    Eigen::Vector3d unproject(const Eigen::Vector2d& pixel, double depth) const;
    // Unit ray direction through a pixel, in world coordinates.
    Eigen::Vector3d rayDirection(const Eigen::Vector2d& pixel) const;

    bool inImage(const Eigen::Vector2d& pixel) const {
        return pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < m_intrinsics.width &&
               pixel.y() < m_intrinsics.height;
    }

private:
    Intrinsics m_intrinsics;
    Eigen::Matrix3d m_rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d m_translation = Eigen::Vector3d::Zero();
};

}  // namespace tessera::ibr

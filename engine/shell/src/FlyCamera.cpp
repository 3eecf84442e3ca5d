#include "tessera/shell/FlyCamera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tessera::shell {
namespace {
constexpr double kRadiansPerPixel = 0.003;
constexpr double kWheelFactor = 1.2;
constexpr double kMaxPitch = 0.49 * std::numbers::pi;
}  // namespace

FlyCamera::FlyCamera(const ibr::CameraKeyframe& home, double speed) : m_home(home), m_speed(speed) {
    jumpTo(home);
}

void FlyCamera::jumpTo(const ibr::CameraKeyframe& pose) {
    m_base = pose.orientation.normalized();
    m_position = pose.position;
    m_fov = pose.fovYDegrees;
    m_yaw = m_pitch = 0;
}

ibr::CameraKeyframe FlyCamera::pose() const {
    // World-to-camera: first the base rotation, then yaw about the camera's y axis (the
    // base's vertical), then pitch about the resulting x axis.
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(m_yaw, Eigen::Vector3d::UnitY()));
    const Eigen::Quaterniond pitch(Eigen::AngleAxisd(m_pitch, Eigen::Vector3d::UnitX()));
    ibr::CameraKeyframe k;
    k.position = m_position;
    k.orientation = (pitch * yaw * m_base).normalized();
    k.fovYDegrees = m_fov;
    return k;
}

void FlyCamera::update(const FlyInput& input, double seconds) {
    if (input.wheel != 0) m_speed = std::clamp(m_speed * std::pow(kWheelFactor, input.wheel), 1e-4, 1e4);
    // Camera y points down (COLMAP): moving the mouse right turns right, up looks up.
    m_yaw -= input.yawPixels * kRadiansPerPixel;
    m_pitch = std::clamp(m_pitch + input.pitchPixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
    const Eigen::Matrix3d toWorld = pose().orientation.toRotationMatrix().transpose();
    const Eigen::Vector3d move(input.right, -input.up, input.forward);  // camera frame
    const double step = m_speed * seconds * (input.fast ? 4.0 : 1.0);
    if (move.squaredNorm() > 0) m_position += toWorld * move.normalized() * step;
}

}  // namespace tessera::shell

#pragma once
// Free navigation for the window: WASD (+ Q/E down/up) in the camera's frame, mouse look
// (yaw about the home camera's up axis, pitch about the camera's right axis, so no roll
// builds up), a speed the wheel scales, a home pose for "reset" and poses to jump to.
// Pure logic: the window feeds it input.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tessera/ibr/CameraPath.h"

namespace tessera::shell {

struct FlyInput {
    double forward = 0, right = 0, up = 0;  // -1..1 per axis (keys held)
    double yawPixels = 0, pitchPixels = 0;  // mouse motion while looking
    double wheel = 0;                       // scroll steps
    bool fast = false;                      // shift
};

class FlyCamera {
public:
    FlyCamera() = default;
    FlyCamera(const ibr::CameraKeyframe& home, double speed);

    void update(const FlyInput& input, double seconds);
    // Puts the camera at `pose` (position, orientation, fov); yaw and pitch start again.
    void jumpTo(const ibr::CameraKeyframe& pose);
    void reset() { jumpTo(m_home); }

    ibr::CameraKeyframe pose() const;
    ibr::Camera camera(int width, int height) const { return ibr::cameraFromKeyframe(pose(), width, height); }
    double speed() const { return m_speed; }

private:
    ibr::CameraKeyframe m_home;
    Eigen::Quaterniond m_base = Eigen::Quaterniond::Identity();  // orientation at the last jump
    Eigen::Vector3d m_position = Eigen::Vector3d::Zero();
    double m_fov = 60;
    double m_yaw = 0, m_pitch = 0;  // radians, relative to m_base
    double m_speed = 1;             // world units per second
};

}  // namespace tessera::shell

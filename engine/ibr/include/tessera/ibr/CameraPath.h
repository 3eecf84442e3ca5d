#pragma once
// Camera paths for walkthroughs: keyframes with a position, an
// orientation, a vertical field of view and a time, interpolated smoothly (cubic Hermite
// with Catmull-Rom tangents on positions and field of view, squad on orientations), saved as
// JSON (docs/camera-paths.md). Pure logic: no Vulkan, no files other than the JSON.
// Safe for untrusted input: load()/fromJson() check every key and value and name the file
// and the key in their errors.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

inline constexpr int kCameraPathVersion = 1;
// Keyframe coordinates and times beyond this are refused as absurd: no capture is that
// large, and such values only render garbage (or overflow a frame count).
inline constexpr double kMaxPathCoordinate = 1e9;

struct CameraKeyframe {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // camera centre, world coordinates
    // World-to-camera rotation (the COLMAP convention of Camera.h), unit length.
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    double fovYDegrees = 60;
    double time = 0;  // seconds, strictly increasing along a path
};

// A keyframe's camera for an image of width x height (square pixels, centred principal
// point).
Camera cameraFromKeyframe(const CameraKeyframe& pose, int width, int height);
// The keyframe that reproduces a camera's pose and vertical field of view.
CameraKeyframe keyframeFromCamera(const Camera& camera, double time);

class CameraPath {
public:
    CameraPath() = default;
    // Validates: finite values, coordinates and times within kMaxPathCoordinate, fov in
    // (0, 180), times strictly increasing. Normalises the
    // quaternions and flips their signs so that neighbours lie in the same hemisphere.
    static Result<CameraPath> fromKeyframes(std::vector<CameraKeyframe> keyframes);
    // `source` names the file in errors ("path.json: keyframes[2].fov_y: ...").
    static Result<CameraPath> fromJson(const nlohmann::json& json, std::string_view source);
    static Result<CameraPath> load(const std::filesystem::path& path);

    nlohmann::json toJson() const;
    Status save(const std::filesystem::path& path) const;  // atomic

    const std::vector<CameraKeyframe>& keyframes() const { return m_keyframes; }
    bool empty() const { return m_keyframes.empty(); }
    double startTime() const { return m_keyframes.empty() ? 0 : m_keyframes.front().time; }
    double endTime() const { return m_keyframes.empty() ? 0 : m_keyframes.back().time; }
    double duration() const { return endTime() - startTime(); }

    // Appends a keyframe (recording); its time must be after the last one.
    Status append(const CameraKeyframe& keyframe);

    // The interpolated pose at `time`, clamped to [startTime, endTime]. Hits every keyframe
    // exactly at its time; C1-continuous in position and field of view. Path not empty.
    CameraKeyframe sample(double time) const;
    Camera cameraAt(double time, int width, int height) const {
        return cameraFromKeyframe(sample(time), width, height);
    }
    // Frames of a walkthrough at `fps`: floor(duration * fps) + 1 (at least 1), saturating at
    // INT64_MAX for absurd durations (callers bound it: tessera-view --max-frames).
    int64_t frameCount(double fps) const;

private:
    std::vector<CameraKeyframe> m_keyframes;
};

struct PathView {
    std::string name;
    Camera camera;
};

// The default walkthrough: through every input view in name order, `secondsPerView` apart,
// smoothly interpolated between them. Errors when there is no view.
Result<CameraPath> defaultPath(std::vector<PathView> views, double secondsPerView = 2.0);

// A free-viewpoint walkthrough: starts and ends at the first and last views of the default
// path, and in between leaves it sideways (along each camera's right axis) by up to
// `sidewaysFraction` times the mean distance between consecutive views.
Result<CameraPath> freeViewpointPath(std::vector<PathView> views, double sidewaysFraction = 0.5,
                                     double secondsPerView = 2.0);

}  // namespace tessera::ibr

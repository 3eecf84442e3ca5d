#include "tessera/ibr/CameraPath.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tessera/core/FileIO.h"

namespace tessera::ibr {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Cubic Hermite basis on [0, 1].
template <class T>
T hermite(const T& p0, const T& m0, const T& p1, const T& m1, double h) {
    const double h2 = h * h, h3 = h2 * h;
    return (2 * h3 - 3 * h2 + 1) * p0 + (h3 - 2 * h2 + h) * m0 + (-2 * h3 + 3 * h2) * p1 +
           (h3 - h2) * m1;
}

// Catmull-Rom tangent (per second) at keyframe i for non-uniform times; one-sided at the
// ends, so the path starts and stops with the speed of its first and last segments.
template <class T, class Get>
T tangent(const std::vector<CameraKeyframe>& k, size_t i, Get get) {
    const size_t n = k.size();
    const size_t a = i == 0 ? 0 : i - 1;
    const size_t b = i + 1 >= n ? n - 1 : i + 1;
    return (get(k[b]) - get(k[a])) / (k[b].time - k[a].time);
}

// Quaternion log and exp on unit quaternions (as pure-imaginary 3-vectors).
Eigen::Vector3d quatLog(const Eigen::Quaterniond& q) {
    const double s = q.vec().norm();
    if (s < 1e-12) return Eigen::Vector3d::Zero();
    return q.vec() * (std::atan2(s, q.w()) / s);
}
Eigen::Quaterniond quatExp(const Eigen::Vector3d& v) {
    const double angle = v.norm();
    if (angle < 1e-12) return Eigen::Quaterniond::Identity();
    const Eigen::Vector3d axis = v * (std::sin(angle) / angle);
    return Eigen::Quaterniond(std::cos(angle), axis.x(), axis.y(), axis.z());
}

// Squad control quaternions at keyframe i (Shoemake's squad, extended to non-uniform
// times): one for the segment that leaves keyframe i and one for the segment that arrives
// there, chosen so that both give the same Catmull-Rom angular velocity (per second) at the
// keyframe. With equal segment durations both reduce to Shoemake's q_i exp(-(L+ + L-)/4).
Eigen::Quaterniond squadControl(const std::vector<CameraKeyframe>& k, size_t i, bool outgoing) {
    if (i == 0 || i + 1 >= k.size()) return k[i].orientation;
    const Eigen::Quaterniond inv = k[i].orientation.conjugate();
    const Eigen::Vector3d next = quatLog(inv * k[i + 1].orientation);      // L+
    const Eigen::Vector3d previous = quatLog(inv * k[i - 1].orientation);  // L-
    const double dtIn = k[i].time - k[i - 1].time, dtOut = k[i + 1].time - k[i].time;
    const Eigen::Vector3d rate = (next - previous) / (dtIn + dtOut);
    const Eigen::Vector3d control =
        outgoing ? Eigen::Vector3d(0.5 * (rate * dtOut - next))
                 : Eigen::Vector3d(-0.5 * (rate * dtIn + previous));
    return (k[i].orientation * quatExp(control)).normalized();
}

Error keyError(std::string_view source, const std::string& key, std::string_view what) {
    return makeError("{}: {}: {}", source, key, what);
}

Result<double> readNumber(const nlohmann::json& object, const char* name,
                          std::string_view source, const std::string& where) {
    const std::string key = where + "." + name;
    if (!object.contains(name)) return keyError(source, key, "missing");
    const auto& value = object[name];
    if (!value.is_number()) return keyError(source, key, "expected a number");
    const double d = value.get<double>();
    if (!std::isfinite(d)) return keyError(source, key, "not a finite number");
    return d;
}

Result<std::vector<double>> readArray(const nlohmann::json& object, const char* name,
                                      size_t size, std::string_view source,
                                      const std::string& where) {
    const std::string key = where + "." + name;
    if (!object.contains(name)) return keyError(source, key, "missing");
    const auto& value = object[name];
    if (!value.is_array() || value.size() != size)
        return keyError(source, key, fmt::format("expected an array of {} numbers", size));
    std::vector<double> out;
    for (const auto& element : value) {
        if (!element.is_number() || !std::isfinite(element.get<double>()))
            return keyError(source, key, "expected finite numbers");
        out.push_back(element.get<double>());
    }
    return out;
}

}  // namespace

Camera cameraFromKeyframe(const CameraKeyframe& pose, int width, int height) {
    Intrinsics in;
    in.width = width;
    in.height = height;
    in.fy = 0.5 * height / std::tan(0.5 * pose.fovYDegrees / kDegrees);
    in.fx = in.fy;
    in.cx = 0.5 * width;
    in.cy = 0.5 * height;
    const Eigen::Matrix3d r = pose.orientation.normalized().toRotationMatrix();
    return Camera(in, r, -r * pose.position);
}

CameraKeyframe keyframeFromCamera(const Camera& camera, double time) {
    CameraKeyframe k;
    k.position = camera.centre();
    k.orientation = camera.quaternion().normalized();
    k.fovYDegrees = 2.0 * std::atan(0.5 * camera.height() / camera.intrinsics().fy) * kDegrees;
    k.time = time;
    return k;
}

Result<CameraPath> CameraPath::fromKeyframes(std::vector<CameraKeyframe> keyframes) {
    for (size_t i = 0; i < keyframes.size(); ++i) {
        CameraKeyframe& k = keyframes[i];
        if (!finite(k.position) || !k.orientation.coeffs().allFinite() ||
            !std::isfinite(k.time) || !std::isfinite(k.fovYDegrees))
            return makeError("keyframe {}: values must be finite", i);
        if (k.position.cwiseAbs().maxCoeff() > kMaxPathCoordinate)
            return makeError("keyframe {}: position ({:g}, {:g}, {:g}) is absurd (coordinates "
                             "beyond {:g})",
                             i, k.position.x(), k.position.y(), k.position.z(), kMaxPathCoordinate);
        if (std::abs(k.time) > kMaxPathCoordinate)
            return makeError("keyframe {}: time {:g} s is absurd (beyond {:g})", i, k.time,
                             kMaxPathCoordinate);
        if (k.orientation.norm() < 1e-9)
            return makeError("keyframe {}: orientation is not a rotation (zero quaternion)", i);
        if (k.fovYDegrees <= 0 || k.fovYDegrees >= 180)
            return makeError("keyframe {}: fov_y {} is outside (0, 180) degrees", i,
                             k.fovYDegrees);
        if (i > 0 && !(k.time > keyframes[i - 1].time))
            return makeError("keyframe {}: time {} is not after the previous keyframe's {}", i,
                             k.time, keyframes[i - 1].time);
        k.orientation.normalize();
        // q and -q are the same rotation: keep neighbours in one hemisphere so that the
        // interpolation takes the short way round.
        if (i > 0 && k.orientation.dot(keyframes[i - 1].orientation) < 0)
            k.orientation.coeffs() = -k.orientation.coeffs();
    }
    CameraPath path;
    path.m_keyframes = std::move(keyframes);
    return path;
}

Result<CameraPath> CameraPath::fromJson(const nlohmann::json& json, std::string_view source) {
    if (!json.is_object()) return makeError("{}: expected a JSON object", source);
    if (json.contains("version")) {
        if (!json["version"].is_number_integer())
            return keyError(source, "version", "expected an integer");
        if (json["version"].get<int64_t>() != kCameraPathVersion)
            return keyError(source, "version",
                            fmt::format("unsupported camera path version {} (this build reads {})",
                                        json["version"].dump(), kCameraPathVersion));
    }
    if (!json.contains("keyframes")) return keyError(source, "keyframes", "missing");
    const auto& list = json["keyframes"];
    if (!list.is_array() || list.empty())
        return keyError(source, "keyframes", "expected a non-empty array");
    std::vector<CameraKeyframe> keyframes;
    for (size_t i = 0; i < list.size(); ++i) {
        const std::string where = fmt::format("keyframes[{}]", i);
        if (!list[i].is_object()) return keyError(source, where, "expected an object");
        CameraKeyframe k;
        TESSERA_TRY(k.time, readNumber(list[i], "time", source, where));
        TESSERA_TRY(k.fovYDegrees, readNumber(list[i], "fov_y", source, where));
        TESSERA_TRY(auto p, readArray(list[i], "position", 3, source, where));
        TESSERA_TRY(auto q, readArray(list[i], "orientation", 4, source, where));
        k.position = {p[0], p[1], p[2]};
        k.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);  // w, x, y, z
        keyframes.push_back(k);
    }
    auto path = fromKeyframes(std::move(keyframes));
    if (!path) return path.error().withContext(source);
    return path;
}

Result<CameraPath> CameraPath::load(const std::filesystem::path& path) {
    TESSERA_TRY(std::string text, readTextFile(path));
    nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded()) return makeError("{}: not valid JSON", path.string());
    return fromJson(json, path.string());
}

nlohmann::json CameraPath::toJson() const {
    nlohmann::json list = nlohmann::json::array();
    for (const CameraKeyframe& k : m_keyframes) {
        const Eigen::Quaterniond& q = k.orientation;
        list.push_back({{"time", k.time},
                        {"position", {k.position.x(), k.position.y(), k.position.z()}},
                        {"orientation", {q.w(), q.x(), q.y(), q.z()}},
                        {"fov_y", k.fovYDegrees}});
    }
    return {{"version", kCameraPathVersion}, {"keyframes", list}};
}

Status CameraPath::save(const std::filesystem::path& path) const {
    return writeTextFileAtomic(path, toJson().dump(2) + "\n");
}

Status CameraPath::append(const CameraKeyframe& keyframe) {
    std::vector<CameraKeyframe> next = m_keyframes;
    next.push_back(keyframe);
    TESSERA_TRY(CameraPath path, fromKeyframes(std::move(next)));
    *this = std::move(path);
    return {};
}

CameraKeyframe CameraPath::sample(double time) const {
    assert(!m_keyframes.empty());
    const auto& k = m_keyframes;
    if (k.size() == 1 || time <= k.front().time) return k.front();
    if (time >= k.back().time) return k.back();
    // The segment [i, i + 1] that holds `time`.
    const auto it = std::upper_bound(k.begin(), k.end(), time,
                                     [](double t, const CameraKeyframe& f) { return t < f.time; });
    const size_t i = static_cast<size_t>(it - k.begin()) - 1;
    const double dt = k[i + 1].time - k[i].time;
    const double h = (time - k[i].time) / dt;

    const auto position = [](const CameraKeyframe& f) { return f.position; };
    const auto fov = [](const CameraKeyframe& f) { return f.fovYDegrees; };
    CameraKeyframe out;
    out.time = time;
    out.position = hermite<Eigen::Vector3d>(
        k[i].position, tangent<Eigen::Vector3d>(k, i, position) * dt, k[i + 1].position,
        tangent<Eigen::Vector3d>(k, i + 1, position) * dt, h);
    out.fovYDegrees = hermite<double>(k[i].fovYDegrees, tangent<double>(k, i, fov) * dt,
                                      k[i + 1].fovYDegrees, tangent<double>(k, i + 1, fov) * dt, h);
    out.fovYDegrees = std::clamp(out.fovYDegrees, 1.0, 179.0);
    const Eigen::Quaterniond a = k[i].orientation.slerp(h, k[i + 1].orientation);
    const Eigen::Quaterniond b =
        squadControl(k, i, true).slerp(h, squadControl(k, i + 1, false));
    out.orientation = a.slerp(2 * h * (1 - h), b).normalized();
    return out;
}

int64_t CameraPath::frameCount(double fps) const {
    if (m_keyframes.empty()) return 0;
    const double frames = std::floor(duration() * fps + 1e-9) + 1;
    if (!(frames < 9e18)) return std::numeric_limits<int64_t>::max();
    return std::max<int64_t>(1, static_cast<int64_t>(frames));
}

Result<CameraPath> defaultPath(std::vector<PathView> views, double secondsPerView) {
    if (views.empty()) return makeError("no input views to make a walkthrough from");
    if (!(secondsPerView > 0)) return makeError("seconds per view must be positive");
    std::stable_sort(views.begin(), views.end(),
                     [](const PathView& a, const PathView& b) { return a.name < b.name; });
    std::vector<CameraKeyframe> keyframes;
    for (size_t i = 0; i < views.size(); ++i)
        keyframes.push_back(keyframeFromCamera(views[i].camera, static_cast<double>(i) * secondsPerView));
    return CameraPath::fromKeyframes(std::move(keyframes));
}

Result<CameraPath> freeViewpointPath(std::vector<PathView> views, double sidewaysFraction,
                                     double secondsPerView) {
    TESSERA_TRY(CameraPath base, defaultPath(std::move(views), secondsPerView));
    std::vector<CameraKeyframe> keyframes = base.keyframes();
    const size_t n = keyframes.size();
    if (n < 2) return base;
    double spacing = 0;
    for (size_t i = 1; i < n; ++i)
        spacing += (keyframes[i].position - keyframes[i - 1].position).norm();
    spacing /= static_cast<double>(n - 1);
    // Midpoints between views are added so that even a two-view path leaves its line.
    std::vector<CameraKeyframe> out;
    for (size_t i = 0; i < n; ++i) {
        if (i > 0) {
            CameraKeyframe mid = base.sample(0.5 * (keyframes[i - 1].time + keyframes[i].time));
            out.push_back(mid);
        }
        out.push_back(keyframes[i]);
    }
    const double last = static_cast<double>(out.size() - 1);
    for (size_t j = 1; j + 1 < out.size(); ++j) {
        // Right axis in world coordinates: the first row of the world-to-camera rotation.
        const Eigen::Vector3d right = out[j].orientation.toRotationMatrix().row(0).transpose();
        const double s = std::sin(std::numbers::pi * static_cast<double>(j) / last);
        out[j].position += right * (sidewaysFraction * spacing * s);
    }
    return CameraPath::fromKeyframes(std::move(out));
}

}  // namespace tessera::ibr

#include "WebJson.h"

#include <cmath>

#include "tessera/format/ChunkLayouts.h"

namespace tessera::web {
namespace {

Result<double> number(const nlohmann::json& json, const char* key, std::string_view what) {
    if (!json.contains(key)) return makeError("{}: no \"{}\"", what, key);
    const nlohmann::json& value = json[key];
    if (!value.is_number()) return makeError("{}: \"{}\" is not a number", what, key);
    const double x = value.get<double>();
    if (!std::isfinite(x)) return makeError("{}: \"{}\" is not finite", what, key);
    return x;
}

Result<std::vector<double>> numbers(const nlohmann::json& json, const char* key, size_t count,
                                    std::string_view what) {
    if (!json.contains(key)) return makeError("{}: no \"{}\"", what, key);
    const nlohmann::json& list = json[key];
    if (!list.is_array() || list.size() != count)
        return makeError("{}: \"{}\" is not an array of {} numbers", what, key, count);
    std::vector<double> out;
    for (const nlohmann::json& value : list) {
        if (!value.is_number() || !std::isfinite(value.get<double>()))
            return makeError("{}: \"{}\" holds a value that is not a finite number", what, key);
        out.push_back(value.get<double>());
    }
    return out;
}

Result<int> imageSide(const nlohmann::json& json, const char* key, std::string_view what) {
    TESSERA_TRY(const double x, number(json, key, what));
    if (x < 1 || x > format::kMaxImageSide || x != std::floor(x))
        return makeError("{}: \"{}\" {} is not a whole number of pixels in 1..{}", what, key, x,
                         format::kMaxImageSide);
    return int(x);
}

}  // namespace

nlohmann::json cameraToJson(const ibr::Camera& camera) {
    const ibr::Intrinsics& k = camera.intrinsics();
    nlohmann::json r = nlohmann::json::array();
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) r.push_back(camera.rotation()(row, col));
    const Eigen::Vector3d& t = camera.translation();
    return {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx},
            {"cy", k.cy}, {"R", r}, {"t", {t.x(), t.y(), t.z()}}};
}

Result<ibr::Camera> cameraFromJson(const nlohmann::json& json, std::string_view what) {
    if (!json.is_object()) return makeError("{}: not a JSON object", what);
    ibr::Intrinsics k;
    TESSERA_TRY(k.width, imageSide(json, "width", what));
    TESSERA_TRY(k.height, imageSide(json, "height", what));
    TESSERA_TRY(k.fx, number(json, "fx", what));
    TESSERA_TRY(k.fy, number(json, "fy", what));
    TESSERA_TRY(k.cx, number(json, "cx", what));
    TESSERA_TRY(k.cy, number(json, "cy", what));
    if (!(k.fx > 0) || !(k.fy > 0)) return makeError("{}: the focal length is not positive", what);
    TESSERA_TRY(const auto r, numbers(json, "R", 9, what));
    TESSERA_TRY(const auto t, numbers(json, "t", 3, what));
    Eigen::Matrix3d rotation;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) rotation(row, col) = r[size_t(row * 3 + col)];
    // A rotation: orthonormal and right-handed (the views' poses are, to the record's precision).
    if ((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
        rotation.determinant() < 0)
        return makeError("{}: \"R\" is not a rotation", what);
    return ibr::Camera(k, rotation, Eigen::Vector3d(t[0], t[1], t[2]));
}

Result<ibr::Camera> cameraFromText(std::string_view text, std::string_view what) {
    const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded()) return makeError("{}: not valid JSON", what);
    return cameraFromJson(json, what);
}

nlohmann::json settingsToJson(const frame::RenderSettings& s) {
    return {{"mode", frame::modeName(s.mode)},
            {"labelTint", s.labelTint},
            {"fillHoles", s.fillHoles},
            {"blendViews", s.blendViews},
            {"confidenceWeights", s.confidenceWeights},
            {"confidenceFill", s.confidenceFill},
            {"agreementFill", s.agreementFill},
            {"exposureAgreement", s.exposureAgreement},
            {"loneViewFill", s.loneViewFill},
            {"visibilityTest", s.visibilityTest},
            {"seamFill", s.seamFill},
            {"bicubic", s.bicubic}};
}

Result<frame::RenderSettings> settingsFromText(std::string_view text) {
    frame::RenderSettings s;
    if (text.empty()) return s;
    const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded() || !json.is_object()) return makeError("settings: not a JSON object");
    const std::pair<const char*, bool*> flags[] = {
        {"labelTint", &s.labelTint},
        {"fillHoles", &s.fillHoles},
        {"confidenceWeights", &s.confidenceWeights},
        {"confidenceFill", &s.confidenceFill},
        {"agreementFill", &s.agreementFill},
        {"exposureAgreement", &s.exposureAgreement},
        {"loneViewFill", &s.loneViewFill},
        {"visibilityTest", &s.visibilityTest},
        {"seamFill", &s.seamFill},
        {"bicubic", &s.bicubic}};
    for (const auto& [key, value] : json.items()) {
        if (key == "mode") {
            if (!value.is_string()) return makeError("settings: \"mode\" is not a string");
            TESSERA_TRY(s.mode, frame::modeFromName(value.get<std::string>()));
            continue;
        }
        if (key == "blendViews") {
            if (!value.is_number_integer() || value.get<int64_t>() < 1 ||
                value.get<int64_t>() > frame::kMaxViewsPerFrame)
                return makeError("settings: \"blendViews\" is not a whole number in 1..{}",
                                 frame::kMaxViewsPerFrame);
            s.blendViews = int(value.get<int64_t>());
            continue;
        }
        bool known = false;
        for (const auto& [name, flag] : flags)
            if (key == name) {
                if (!value.is_boolean()) return makeError("settings: \"{}\" is not true or false", key);
                *flag = value.get<bool>();
                known = true;
            }
        if (!known) return makeError("settings: unknown setting \"{}\"", key);
    }
    return s;
}

}  // namespace tessera::web

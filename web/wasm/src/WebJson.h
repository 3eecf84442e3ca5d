#pragma once
// The JSON the web player and the core exchange: cameras and render settings. Cameras:
//   {"width", "height", "fx", "fy", "cx", "cy", "R": [9, row-major world-to-camera], "t": [3]}
// Settings: RenderSettings' fields by name, the mode by modeName ("selective", "fplan", ...).
// Input comes from a page: every value is checked and an error names the key.

#include <nlohmann/json.hpp>

#include <string_view>

#include "tessera/core/Result.h"
#include "tessera/frame/RenderSettings.h"
#include "tessera/ibr/Camera.h"

namespace tessera::web {

nlohmann::json cameraToJson(const ibr::Camera& camera);
// `what` names the camera in errors ("frame: camera").
Result<ibr::Camera> cameraFromJson(const nlohmann::json& json, std::string_view what);
// Parses text first; an error says it is not JSON.
Result<ibr::Camera> cameraFromText(std::string_view text, std::string_view what);

nlohmann::json settingsToJson(const frame::RenderSettings& settings);
// Keys left out keep their defaults; an unknown key is an error (a misspelt setting).
Result<frame::RenderSettings> settingsFromText(std::string_view text);

}  // namespace tessera::web

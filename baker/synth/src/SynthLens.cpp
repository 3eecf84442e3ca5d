#include "SynthLens.h"

#include <charconv>
#include <string>

namespace tessera::synth {

Result<ibr::Lens> parseSynthLens(std::string_view text) {
    if (text == "pinhole") return ibr::Lens{};
    if (text == "simple-radial") return ibr::Lens{ibr::LensModel::SimpleRadial, {0.05}};
    if (text == "opencv") return ibr::Lens{ibr::LensModel::OpenCV, {-0.06, 0.01, 0.0008, -0.0005}};
    const size_t colon = text.find(':');
    const std::string_view name = text.substr(0, colon);
    const auto model = ibr::lensModelFromName(name);
    if (!model)
        return makeError("synth: --lens '{}': expected pinhole, simple-radial, opencv or MODEL:COEFFICIENTS "
                         "(COLMAP's model name, e.g. SIMPLE_RADIAL:0.03)",
                         text);
    ibr::Lens lens{*model, {}};
    std::string_view rest = colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
    while (!rest.empty()) {
        const size_t comma = rest.find(',');
        const std::string item(rest.substr(0, comma));
        double value = 0;
        try {
            size_t used = 0;
            value = std::stod(item, &used);
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            return makeError("synth: --lens '{}': '{}' is not a number", text, item);
        }
        lens.coefficients.push_back(value);
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    }
    if (static_cast<int>(lens.coefficients.size()) != ibr::lensCoefficientCount(*model))
        return makeError("synth: --lens '{}': {} takes {} coefficients", text, name, ibr::lensCoefficientCount(*model));
    return lens;
}

colmap::Camera lensCamera(uint32_t id, const ibr::Intrinsics& k, const ibr::Lens& lens) {
    colmap::Camera cam;
    cam.id = id;
    cam.width = static_cast<uint64_t>(k.width);
    cam.height = static_cast<uint64_t>(k.height);
    if (lens.model == ibr::LensModel::SimplePinhole || lens.model == ibr::LensModel::Pinhole) {
        cam.model = colmap::CameraModel::Pinhole;
        cam.params = {k.fx, k.fy, k.cx, k.cy};
        return cam;
    }
    cam.model = static_cast<colmap::CameraModel>(lens.model);
    const int pinholePart = colmap::cameraModelParamCount(cam.model) - ibr::lensCoefficientCount(lens.model);
    cam.params = pinholePart == 3 ? std::vector<double>{k.fx, k.cx, k.cy} : std::vector<double>{k.fx, k.fy, k.cx, k.cy};
    cam.params.insert(cam.params.end(), lens.coefficients.begin(), lens.coefficients.end());
    return cam;
}

}  // namespace tessera::synth

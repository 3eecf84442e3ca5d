// The held-out cameras of a package's metadata.
#include "tessera/frame/TestCamera.h"

#include <cmath>

#include <fmt/format.h>

#include "tessera/ibr/PackageCamera.h"

namespace tessera::frame {
namespace {

// A held-out photo's lens: a known model with its number of finite coefficients.
Result<ibr::Lens> lensOf(const nlohmann::json& lens) {
    const std::string name = lens.at("model").get<std::string>();
    const auto model = ibr::lensModelFromName(name);
    if (!model) return makeError("unknown lens model '{}'", name);
    ibr::Lens out{*model, lens.at("coefficients").get<std::vector<double>>()};
    if (static_cast<int>(out.coefficients.size()) != ibr::lensCoefficientCount(*model))
        return makeError("lens model {} has {} coefficients, not {}", name, ibr::lensCoefficientCount(*model),
                         out.coefficients.size());
    for (double c : out.coefficients)
        if (!std::isfinite(c)) return makeError("lens model {}: a coefficient is not finite", name);
    return out;
}

// The size and pinhole part of a test camera or lens record, at the identity pose.
format::CameraRecord pinholeRecordOf(const nlohmann::json& j) {
    format::CameraRecord r;
    r.width = j.at("width").get<uint32_t>();
    r.height = j.at("height").get<uint32_t>();
    r.fx = j.at("fx");
    r.fy = j.at("fy");
    r.cx = j.at("cx");
    r.cy = j.at("cy");
    r.rotation = {1, 0, 0, 0};
    r.translation = {0, 0, 0};
    return r;
}

// The photo's frame of a lens record: its size and pinhole part, checked as a camera is.
Result<ibr::Intrinsics> lensFrameOf(const nlohmann::json& lens) {
    const format::CameraRecord r = pinholeRecordOf(lens);
    TESSERA_CHECK(ibr::checkCameraRecord(r));
    return ibr::Intrinsics{r.fx, r.fy, r.cx, r.cy, static_cast<int>(r.width), static_cast<int>(r.height)};
}

}  // namespace

Result<std::vector<TestCamera>> testCamerasOf(const format::PackageReader& reader) {
    TESSERA_TRY(auto meta, reader.metadata());
    std::vector<TestCamera> out;
    if (!meta.contains("test_cameras")) return out;
    try {
        for (const auto& t : meta.at("test_cameras")) {
            format::CameraRecord r = pinholeRecordOf(t);
            r.rotation = t.at("rotation").get<std::array<double, 4>>();
            r.translation = t.at("translation").get<std::array<double, 3>>();
            const std::string name = t.at("name").get<std::string>();
            if (Status usable = ibr::checkCameraRecord(r); !usable)
                return usable.error().withContext(
                    fmt::format("{}: test camera {}", reader.name(), name));
            const std::filesystem::path image(t.value("image", std::string()));
            std::filesystem::path inCapture = image.filename();
            if (image.is_absolute() && meta.contains("source") && meta.at("source").is_string()) {
                const auto relative = image.lexically_relative(meta.at("source").get<std::string>());
                if (!relative.empty() && *relative.begin() != "..") inCapture = relative;
            }
            out.push_back({name, image, inCapture, ibr::cameraFromRecord(r), {}, {}});
            if (t.contains("lens")) {
                auto lens = lensOf(t.at("lens"));
                auto frame = lensFrameOf(t.at("lens"));
                const std::string context = fmt::format("{}: test camera {}: lens", reader.name(), name);
                if (!lens) return lens.error().withContext(context);
                if (!frame) return frame.error().withContext(context);
                out.back().lens = std::move(*lens);
                out.back().photo = *frame;
            }
        }
    } catch (const std::exception& e) {
        return makeError("{}: bad test_cameras metadata: {}", reader.name(), e.what());
    }
    return out;
}

}  // namespace tessera::frame

// Photos taken through a lens with distortion, end to end: the synthetic street photographed
// through COLMAP's SIMPLE_RADIAL (a pincushion) and OPENCV (a barrel with tangential terms)
// models, baked (the import undistorts the photos, cut to the pixels that see into them) and
// evaluated (each held-out photo scored as it is, in its own frame: the render resampled onto
// its pixels through the lens), scores within 0.1 dB of its pinhole twin. And --eval finds
// the held-out photos of a package whose capture has moved, or says where it looked.
#include <nlohmann/json.hpp>

#include "ViewerTestUtil.h"

namespace tessera::app::test {
namespace {

const fs::path kBin = TESSERA_BIN_DIR;

struct Baked {
    fs::path capture, package;
    double psnr = 0;  // selective, the mean over the held-out photos
};

std::string run(const fs::path& program, const std::vector<std::string>& args) {
    const RunResult r = runCommand(commandLine(program, args));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return r.output;
}

double selectivePsnr(const fs::path& json) {
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.contains("mean")) return 0;
    return j["mean"]["psnr"]["selective"].get<double>();
}

// The default street (its default views, test views and seed) at a small size, through `lens`.
Baked bake(const fs::path& dir, const std::string& lens) {
    Baked b{dir / lens, dir / (lens + ".tpk")};
    run(kBin / "tessera-bake", {"synth", "--quiet", "--out", b.capture.string(), "--size", "320x214", "--lens", lens});
    run(kBin / "tessera-bake", {"bake", "--quiet", b.capture.string(), "--out", b.package.string()});
    const fs::path json = dir / (lens + ".json");
    run(kBin / "tessera-view", {b.package.string(), "--eval", "--json", json.string()});
    b.psnr = selectivePsnr(json);
    std::printf("[ lens ] %s: selective %.3f dB\n", lens.c_str(), b.psnr);
    return b;
}

TEST(LensEval, DistortedPhotosScoreAsTheirPinholeTwin) {
    const fs::path dir = scratchDir("lens");
    const Baked pinhole = bake(dir, "pinhole");
    ASSERT_GT(pinhole.psnr, 15.0);
    for (const std::string lens : {"simple-radial", "opencv"}) {
        const Baked distorted = bake(dir, lens);
        EXPECT_NEAR(distorted.psnr, pinhole.psnr, 0.1) << lens;
    }

    // The capture moves: the photos are looked for where the bake found them, and beside the
    // package by their path in the capture; found nowhere, one line says where.
    const Baked& moved = pinhole;
    const fs::path elsewhere = dir / "moved";
    fs::rename(moved.capture, elsewhere);
    const RunResult lost = runCommand(commandLine(kBin / "tessera-view", {moved.package.string(), "--eval"}));
    EXPECT_NE(lost.exitCode, 0);
    EXPECT_NE(lost.output.find("is not found (looked at "), std::string::npos) << lost.output;
    EXPECT_NE(lost.output.find((moved.capture / "gt" / "images").string()), std::string::npos) << lost.output;
    EXPECT_NE(lost.output.find("--photos DIR"), std::string::npos) << lost.output;
    // --photos DIR: the folder of the photos, or the capture folder itself.
    for (const fs::path& photos : {elsewhere / "gt" / "images", elsewhere}) {
        const fs::path json = dir / "moved.json";
        run(kBin / "tessera-view", {moved.package.string(), "--eval", "--photos", photos.string(), "--json", json.string()});
        EXPECT_DOUBLE_EQ(selectivePsnr(json), pinhole.psnr) << photos;
    }
    // A package inside the moved capture folder finds them by their path in the capture.
    const fs::path inside = elsewhere / "scene.tpk";
    fs::copy_file(moved.package, inside);
    const fs::path json = dir / "inside.json";
    run(kBin / "tessera-view", {inside.string(), "--eval", "--json", json.string()});
    EXPECT_DOUBLE_EQ(selectivePsnr(json), pinhole.psnr);
}

}  // namespace
}  // namespace tessera::app::test

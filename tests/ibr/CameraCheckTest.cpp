// The camera rules shared by the baker's import and the runtime (CameraCheck.h).
#include <gtest/gtest.h>

#include "tessera/ibr/CameraCheck.h"
#include "tessera/ibr/CameraPath.h"
#include "tessera/ibr/PackageCamera.h"

namespace tessera::ibr {
namespace {

format::CameraRecord goodRecord() {
    format::CameraRecord r;
    r.name = "v.jpg";
    r.width = 320;
    r.height = 214;
    r.fx = r.fy = 300;
    r.cx = 160;
    r.cy = 107;
    return r;
}

void expectRefused(const format::CameraRecord& r, const std::string& what) {
    const Status s = checkCameraRecord(r);
    ASSERT_FALSE(s.ok()) << what;
    EXPECT_NE(s.error().message.find(what), std::string::npos) << s.error().message;
}

TEST(CameraCheck, AcceptsOrdinaryCamerasAndRefusesUnusableOnes) {
    EXPECT_TRUE(checkCameraRecord(goodRecord()).ok());
    auto r = goodRecord();
    r.fx = r.fy = 1e-6;
    expectRefused(r, "field of view");
    r = goodRecord();
    r.fy = -3;
    expectRefused(r, "positive");
    r = goodRecord();
    r.cx = 1e6;
    expectRefused(r, "principal point");
    r = goodRecord();
    r.rotation = {0.5, 0, 0, 0};
    expectRefused(r, "norm");
    r = goodRecord();
    r.rotation = {1, 0, 0, std::nan("")};
    expectRefused(r, "not finite");
    r = goodRecord();
    r.translation = {0, 1e300, 0};
    expectRefused(r, "absurd");
    r = goodRecord();
    r.width = 0;
    expectRefused(r, "empty");
}

// What the check accepts, the runtime renders: the default path through the most extreme
// accepted cameras loads ("fov_y 180" included).
TEST(CameraCheck, AcceptedCamerasMakeALoadableDefaultPath) {
    auto wide = goodRecord();
    wide.fx = wide.fy = 3.0;  // about 178 degrees across: still accepted
    ASSERT_TRUE(checkCameraRecord(wide).ok());
    auto far = goodRecord();
    far.translation = {kMaxTranslation, -kMaxTranslation, kMaxTranslation};
    ASSERT_TRUE(checkCameraRecord(far).ok());
    auto path = defaultPath({{"a", cameraFromRecord(wide)}, {"b", cameraFromRecord(far)}});
    EXPECT_TRUE(path.ok()) << path.error().message;
}

}  // namespace
}  // namespace tessera::ibr

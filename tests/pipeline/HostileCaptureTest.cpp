// Hostile and broken captures: each case is refused with an error that names the file (and
// the image or camera), before any expensive work, and leaves no package behind.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "PipelineTestUtil.h"
#include "bake/Bake.h"
#include "import/CaptureImport.h"
#include "import/ImageFile.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Progress.h"

using namespace tessera;
using namespace tessera::baker;
namespace fs = std::filesystem;

namespace {

class HostileCapture : public ::testing::Test {
protected:
    void SetUp() override { Progress::setQuiet(true); }
};

template <class T>
void expectError(const Result<T>& r, std::initializer_list<std::string> parts) {
    ASSERT_FALSE(r.ok());
    for (const std::string& part : parts)
        EXPECT_NE(r.error().message.find(part), std::string::npos)
            << "missing '" << part << "' in: " << r.error().message;
}

// Rewrites the tiny capture's model with `edit` applied.
template <class Edit>
void editModel(const fs::path& dir, Edit edit) {
    auto model = colmap::readModel(dir / "sparse");
    ASSERT_TRUE(model.ok()) << model.error().message;
    edit(*model);
    ASSERT_TRUE(colmap::writeModel(*model, dir / "sparse", colmap::ModelFormat::Text).ok());
}

void writeBytes(const fs::path& path, const std::vector<uchar>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::vector<uchar> jpegBytes(int width, int height) {
    cv::Mat pixels(height, width, CV_8UC3);
    cv::randu(pixels, 0, 255);
    std::vector<uchar> bytes;
    EXPECT_TRUE(cv::imencode(".jpg", pixels, bytes, {cv::IMWRITE_JPEG_QUALITY, 90}));
    return bytes;
}

uint32_t crc32(const uchar* data, size_t n) {
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; ++i) {
        c ^= data[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

// A PNG whose header claims width x height but holds almost nothing: a decompression bomb's
// shape (the real one is 100 KB of zlib that inflates to 2.7 GB).
std::vector<uchar> pngClaiming(uint32_t width, uint32_t height) {
    std::vector<uchar> out = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    auto be32 = [&](uint32_t v) {
        for (int s = 24; s >= 0; s -= 8) out.push_back(uchar(v >> s));
    };
    auto chunk = [&](const char* type, std::vector<uchar> body) {
        be32(uint32_t(body.size()));
        const size_t start = out.size();
        out.insert(out.end(), type, type + 4);
        out.insert(out.end(), body.begin(), body.end());
        be32(crc32(out.data() + start, out.size() - start));
    };
    std::vector<uchar> ihdr;
    for (uint32_t v : {width, height})
        for (int s = 24; s >= 0; s -= 8) ihdr.push_back(uchar(v >> s));
    ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit RGB
    chunk("IHDR", ihdr);
    chunk("IDAT", {0x78, 0x9C, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});
    chunk("IEND", {});
    return out;
}

}  // namespace

TEST_F(HostileCapture, ImagesTooSmallForASuperpixelAreRefused) {
    for (int side : {1, 2}) {
        fs::path dir = pipeline_test::makeTinyCapture(fmt::format("tiny-{}", side));
        editModel(dir, [&](colmap::Model& m) {
            m.cameras[1].width = m.cameras[1].height = uint64_t(side);
            m.cameras[1].params = {2.0 * side, 2.0 * side, side / 2.0, side / 2.0};
        });
        for (int v = 0; v < 3; ++v)
            cv::imwrite((dir / "images" / fmt::format("img{}.png", v)).string(),
                        cv::Mat(side, side, CV_8UC3, cv::Scalar(9, 9, 9)));
        const fs::path out = pipeline_test::scratch(fmt::format("tiny-{}-out", side)) / "scene.tpk";
        auto report = bakeCapture(dir, out, BakeOptions{});
        expectError(report, {"sparse", "img0.png", "camera 1", "too small", "superpixel size"});
        EXPECT_TRUE(fs::is_empty(out.parent_path()));
    }
}

TEST_F(HostileCapture, DecompressionBombIsRefusedFromItsHeader) {
    fs::path dir = pipeline_test::makeTinyCapture("bomb");
    writeBytes(dir / "images" / "img1.png", pngClaiming(30000, 30000));
    // The camera says 64x48: the header alone refuses it (over the pixel limit), nothing is
    // decoded.
    expectError(importCapture(dir, {}), {"img1.png", "30000x30000", "--max-image-pixels"});
    ImageExpectations small;
    small.width = 64;
    small.height = 48;
    small.maxPixels = uint64_t{1} << 40;
    const auto claim = pngClaiming(30000, 30000);
    expectError(decodeColourImage(std::as_bytes(std::span(claim)), "big.png", small),
                {"big.png", "30000x30000", "64x48"});

    // A camera that claims the bomb's size is refused before any photo is read.
    editModel(dir, [](colmap::Model& m) {
        m.cameras[1].width = m.cameras[1].height = 30000;
        m.cameras[1].params = {30000, 30000, 15000, 15000};
    });
    expectError(importCapture(dir, {}), {"sparse", "camera 1", "30000x30000", "--max-image-pixels", "--max-size"});

    // And a photo over the limit is refused by its header even when its camera agrees.
    ImageExpectations expect;
    expect.width = expect.height = 30000;
    const auto bomb = pngClaiming(30000, 30000);
    expect.maxPixels = 100'000'000;
    expectError(decodeColourImage(std::as_bytes(std::span(bomb)), "bomb.png", expect),
                {"bomb.png", "30000x30000", "--max-image-pixels"});
}

TEST_F(HostileCapture, TruncatedJpegsAreErrors) {
    const std::vector<uchar> whole = jpegBytes(64, 48);
    ImageExpectations expect;
    expect.width = 64;
    expect.height = 48;
    auto intact = decodeColourImage(std::as_bytes(std::span(whole)), "whole.jpg", expect);
    ASSERT_TRUE(intact.ok()) << intact.error().message;
    EXPECT_EQ(intact->cols, 64);

    size_t headerEnd = 0;  // the start of scan: everything before it is header
    for (size_t i = 0; i + 1 < whole.size(); ++i)
        if (whole[i] == 0xFF && whole[i + 1] == 0xDA) {
            headerEnd = i;
            break;
        }
    ASSERT_GT(headerEnd, 0u);
    for (size_t keep : {whole.size() / 2, whole.size() * 9 / 10, whole.size() * 99 / 100,
                        whole.size() - 2, headerEnd}) {
        const std::vector<uchar> cut(whole.begin(), whole.begin() + std::ptrdiff_t(keep));
        expectError(decodeColourImage(std::as_bytes(std::span(cut)), "cut.jpg", expect),
                    {"cut.jpg", "JPEG"});
    }

    // Through the importer: the photo is named.
    fs::path dir = pipeline_test::makeTinyCapture("truncated");
    const std::vector<uchar> half(whole.begin(), whole.begin() + std::ptrdiff_t(whole.size() / 2));
    writeBytes(dir / "images" / "img2.png", half);  // the name says PNG, the bytes JPEG
    expectError(importCapture(dir, {}), {"img2.png", "truncated"});
}

TEST_F(HostileCapture, NotAnImageAndEmptyFile) {
    const std::string text = "hello, not an image";
    expectError(decodeColourImage(std::as_bytes(std::span(text)), "x.jpg", {}), {"x.jpg", "not a JPEG, PNG or TIFF"});
    // A PNG whose signature is broken is not a PNG: it must not reach OpenCV, which would try
    // its other decoders on it (fuzzing found GDCM asserting on such a file).
    cv::Mat pixels(8, 8, CV_8UC3, cv::Scalar(1, 2, 3));
    std::vector<uchar> broken;
    ASSERT_TRUE(cv::imencode(".png", pixels, broken));
    broken[6] = '1';
    expectError(decodeColourImage(std::as_bytes(std::span(broken)), "sig.png", {}), {"sig.png", "not a JPEG, PNG or TIFF"});
    std::vector<uchar> gif = {'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0, 0, 0, 0};
    expectError(decodeColourImage(std::as_bytes(std::span(gif)), "x.gif", {}), {"x.gif", "not a JPEG, PNG or TIFF"});
    expectError(decodeColourImage({}, "empty.png", {}), {"empty.png", "empty"});
    const std::vector<uchar> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0};
    expectError(decodeColourImage(std::as_bytes(std::span(png)), "h.png", {}), {"h.png", "PNG"});
}

TEST_F(HostileCapture, DuplicateImageNamesAreRefused) {
    fs::path dir = pipeline_test::makeTinyCapture("duplicate");
    editModel(dir, [](colmap::Model& m) { m.images[3].name = "img0.png"; });
    expectError(importCapture(dir, {}), {"sparse", "images 1 and 3", "img0.png"});
}

TEST_F(HostileCapture, CamerasTheRuntimeCannotUseAreRefused) {
    fs::path dir = pipeline_test::makeTinyCapture("focal");
    editModel(dir, [](colmap::Model& m) { m.cameras[1].params = {1e-6, 1e-6, 32, 24}; });
    expectError(importCapture(dir, {}), {"sparse", "image 1 (img0.png)", "camera 1", "field of view"});

    fs::path dir2 = pipeline_test::makeTinyCapture("principal");
    editModel(dir2, [](colmap::Model& m) { m.cameras[1].params = {60, 60, 5000, 24}; });
    expectError(importCapture(dir2, {}), {"sparse", "camera 1", "principal point"});

    fs::path dir3 = pipeline_test::makeTinyCapture("quaternion");
    editModel(dir3, [](colmap::Model& m) { m.images[2].rotation = Eigen::Quaterniond(2, 0, 0, 0); });
    expectError(importCapture(dir3, {}), {"sparse", "image 2 (img1.png)", "norm"});

    fs::path dir4 = pipeline_test::makeTinyCapture("translation");
    editModel(dir4, [](colmap::Model& m) { m.images[3].translation = Eigen::Vector3d(1e300, 0, 0); });
    expectError(importCapture(dir4, {}), {"sparse", "image 3 (img2.png)", "translation"});
}

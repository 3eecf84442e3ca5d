// The evaluation's PSNR and SSIM (pure code in engine/eval) against OpenCV's quality module
// on a few images: within 1e-3 (OpenCV computes in 32-bit floats, engine/eval in doubles).
// SSIM: QualitySSIM's per-channel scores of the RGB image, averaged. PSNR: QualityPSNR of
// the image seen as one channel (the MSE over all R, G, B samples), which is what
// engine/eval reports.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/quality.hpp>

#include "TestImages.h"
#include "tessera/eval/ImageMetrics.h"

namespace tessera::eval::test {
namespace {

cv::Mat toMat(const Image& img) {
    cv::Mat m(img.height, img.width, CV_8UC3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            m.at<cv::Vec3b>(y, x) = cv::Vec3b(p[0], p[1], p[2]);
        }
    return m;
}

void expectAgreement(const Image& a, const Image& b, const std::string& what) {
    const cv::Mat ma = toMat(a), mb = toMat(b);
    const cv::Scalar ssimCv = cv::quality::QualitySSIM::compute(ma, mb, cv::noArray());
    const double expectedSsim = (ssimCv[0] + ssimCv[1] + ssimCv[2]) / 3.0;
    const double ours = *ssim(a, b);
    EXPECT_NEAR(ours, expectedSsim, 1e-3) << what;
    const cv::Scalar psnrCv =
        cv::quality::QualityPSNR::compute(ma.reshape(1), mb.reshape(1), cv::noArray());
    EXPECT_NEAR(*psnr(a, b), psnrCv[0], 1e-3) << what;
    std::printf("[ metrics ] %-22s SSIM %.6f (OpenCV %.6f)  PSNR %.4f dB (OpenCV %.4f)\n",
                what.c_str(), ours, expectedSsim, *psnr(a, b), psnrCv[0]);
}

TEST(OpenCvAgreement, SsimAndPsnrMatchTheQualityModule) {
    const Image a = texturedImage(97, 61, 11);  // odd sizes: borders on every side
    expectAgreement(a, addNoise(a, 6, 12), "mild noise");
    expectAgreement(a, addNoise(a, 45, 13), "strong noise");
    expectAgreement(a, boxBlur(a), "blur");
    expectAgreement(a, texturedImage(97, 61, 14), "another image");
    const Image small = texturedImage(9, 7, 15);  // smaller than the 11x11 window
    expectAgreement(small, addNoise(small, 20, 16), "9x7, under the window");
}

// resizeBilinear (--eval --render-scale's upscale) is OpenCV's INTER_LINEAR: the same
// centre-to-centre mapping and clamped edges; OpenCV's weights are 11-bit fixed point, so a
// sample may differ by 1.
TEST(OpenCvAgreement, BilinearUpscaleMatchesInterLinear) {
    const Image a = texturedImage(37, 23, 21);
    for (const auto& [w, h] : {std::pair{74, 46}, std::pair{148, 92}, std::pair{50, 31}}) {
        const Image ours = resizeBilinear(a, w, h);
        cv::Mat expected;
        cv::resize(toMat(a), expected, cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
        ASSERT_EQ(ours.width, w);
        ASSERT_EQ(ours.height, h);
        int worst = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int k = 0; k < 3; ++k)
                    worst = std::max(worst, std::abs(int(ours.at(x, y)[k]) -
                                                     int(expected.at<cv::Vec3b>(y, x)[k])));
        EXPECT_LE(worst, 1) << w << "x" << h;
    }
}

}  // namespace
}  // namespace tessera::eval::test

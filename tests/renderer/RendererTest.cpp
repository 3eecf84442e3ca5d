// The renderer on a synthetic capture: quality against the ground truth, golden images,
// validation over a few frames, streaming with a tiny budget and a corrupt view, and the
// frame time per mode at 1280x720.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "RendererTestCapture.h"
#include "tessera/core/FileIO.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/PackageStream.h"
#include "tessera/format/PackageWriter.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/vulkan/FrameRing.h"
#include "vulkan/VulkanFixture.h"

namespace fs = std::filesystem;
using namespace tessera;
using renderer::RenderMode;

namespace {

const RendererCapture& capture() { return rendererCapture(); }

struct Rgba {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;
};

Rgba readPng(const fs::path& path) {
    Rgba img;
    int channels = 0;
    stbi_uc* p = stbi_load(path.string().c_str(), &img.width, &img.height, &channels, 4);
    if (!p) return img;
    img.pixels.assign(p, p + size_t(img.width) * size_t(img.height) * 4);
    stbi_image_free(p);
    return img;
}

void writePng(const fs::path& path, int w, int h, const std::vector<uint8_t>& rgba) {
    fs::create_directories(path.parent_path());
    stbi_write_png(path.string().c_str(), w, h, 4, rgba.data(), w * 4);
}

double psnr(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    double se = 0;
    size_t n = 0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
        if (i % 4 == 3) continue;
        const double d = double(a[i]) - double(b[i]);
        se += d * d;
        ++n;
    }
    const double mse = se / double(std::max<size_t>(n, 1));
    return mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

// The sum of squared horizontal differences of an RGBA image: how much detail it holds.
double gradientEnergy(const std::vector<uint8_t>& img, int w, int h) {
    double e = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x + 1 < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const double d = double(img[(size_t(y) * w + x + 1) * 4 + c]) - double(img[(size_t(y) * w + x) * 4 + c]);
                e += d * d;
            }
    return e;
}

class RendererTest : public vk::test::VulkanFixture {
protected:
    static inline double s_selectiveGap = -1000.0;
    void SetUp() override {
        VulkanFixture::SetUp();
        if (IsSkipped() || HasFatalFailure()) return;
        ASSERT_TRUE(capture().error.empty()) << capture().error;
    }
    std::unique_ptr<renderer::Renderer> open(renderer::RendererOptions options = {},
                                             const fs::path& package = capture().package) {
        auto r = renderer::Renderer::open(device(), package, options);
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
        return r.ok() ? std::move(r).value() : nullptr;
    }
};

TEST_F(RendererTest, ModesAgainstGroundTruth) {
    auto r = open();
    ASSERT_TRUE(r);
    ASSERT_FALSE(r->testCameras().empty());
    std::array<double, 4> meanTest{};
    for (RenderMode mode : renderer::kAllModes) {
        // At an input camera every mode gives back (nearly) the input image.
        const auto& input = r->views()[0];
        auto pixels = r->renderToPixels(input.camera, {mode});
        ASSERT_TRUE(pixels.ok()) << pixels.error().message;
        const Rgba ref = readPng(capture().dir / "images" / input.name);
        ASSERT_EQ(ref.pixels.size(), pixels->size());
        const double atInput = psnr(*pixels, ref.pixels);
        const fs::path outDir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "renders";
        writePng(outDir / (std::string(renderer::modeName(mode)) + "_input.png"), ref.width,
                 ref.height, *pixels);
        for (const auto& test : r->testCameras()) {
            auto out = r->renderToPixels(test.camera, {mode});
            ASSERT_TRUE(out.ok()) << out.error().message;
            const Rgba gt = readPng(capture().dir / "gt" / "images" / test.name);
            ASSERT_EQ(gt.pixels.size(), out->size()) << test.name;
            const double value = psnr(*out, gt.pixels);
            writePng(fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "renders" /
                         (std::string(renderer::modeName(mode)) + "_" + test.name),
                     gt.width, gt.height, *out);
            meanTest[size_t(mode)] += value / double(r->testCameras().size());
            std::printf("[ psnr ] %-9s %-12s %.2f dB\n", renderer::modeName(mode),
                        test.name.c_str(), value);
            // The floor sits a margin under what lavapipe renders of this capture per camera
            // and mode (the lines above print it), so that a regression fails and noise does not.
            EXPECT_GT(value, 18.0) << renderer::modeName(mode) << " at " << test.name;
        }
        std::printf("[ psnr ] %-9s at input %.2f dB, test mean %.2f dB\n",
                    renderer::modeName(mode), atInput, meanTest[size_t(mode)]);
        // The blend weights' epipole factor (ibr::epipoleFactor) makes the view at its own
        // camera the blend wherever its surface is the one drawn, so an input camera renders
        // close to its photo in every mode (the one-view bound is SingleViewReproducesInput's);
        // without the factor it falls far under this floor.
        EXPECT_GT(atInput, 29.0) << renderer::modeName(mode);
    }
    const double best = *std::max_element(meanTest.begin() + 1, meanTest.end());
    std::printf("[ psnr ] selective %.2f dB, best single mode %.2f dB (criterion: >= best - 0.3)\n",
                meanTest[0], best);
    s_selectiveGap = best - meanTest[0];
}

// The selection's criterion: selective within 0.3 dB of the best single mode on average over
// the test cameras, since choosing a method per superpixel must never cost more than always
// using the best one (ModesAgainstGroundTruth prints both means).
TEST_F(RendererTest, SelectiveWithinBestSingleMode) {
    ASSERT_GE(s_selectiveGap, -100.0) << "run ModesAgainstGroundTruth first";
    EXPECT_LE(s_selectiveGap, 0.3);
}

// With one view per frame, rendering an input camera is projective texturing of that view
// onto itself: every method must give the input image back almost exactly.
TEST_F(RendererTest, SingleViewReproducesInput) {
    renderer::RendererOptions options;
    options.viewsPerFrame = 1;
    auto r = open(options);
    ASSERT_TRUE(r);
    const auto& input = r->views()[2];
    const Rgba ref = readPng(capture().dir / "images" / input.name);
    for (RenderMode mode : renderer::kAllModes) {
        auto pixels = r->renderToPixels(input.camera, {mode});
        ASSERT_TRUE(pixels.ok()) << pixels.error().message;
        ASSERT_EQ(ref.pixels.size(), pixels->size());
        const double value = psnr(*pixels, ref.pixels);
        // Only superpixels without depth (sky) are left out: a few percent of this capture.
        EXPECT_LT(r->lastStats().holeFraction, 0.06) << renderer::modeName(mode);
        EXPECT_GT(r->lastStats().holeFraction, 0.0) << "hole counter not read back";
        std::printf("[ psnr ] %-9s one view at %s: %.2f dB\n", renderer::modeName(mode),
                    input.name.c_str(), value);
        // Not exact: the package stores the image as JPEG.
        EXPECT_GT(value, 32.0) << renderer::modeName(mode);
    }
}

// How a layer samples its photo (RenderSettings::bicubic). Rendered at an input camera whose
// principal point moves by half a pixel, one view, FPLAN: every novel pixel centre falls
// halfway between two texel centres of the photo, whatever the depth. The bilinear gives
// their mean; the Catmull-Rom bicubic weighs the four texels around by (-1, 9, 9, -1) / 16,
// and so keeps the detail the mean averages away. At the camera itself both give the photo
// (the kernel interpolates), which is the reference the shifted renders are checked against.
TEST_F(RendererTest, BicubicSamplingKeepsTheDetailBilinearAverages) {
    renderer::RendererOptions options;
    options.viewsPerFrame = 1;
    auto r = open(options);
    ASSERT_TRUE(r);
    const ibr::Camera& camera = r->views()[2].camera;
    ibr::Intrinsics shifted = camera.intrinsics();
    shifted.cx += 0.5;
    const ibr::Camera moved(shifted, camera.rotation(), camera.translation());
    // One layer drawn as it is: no confidence weights or fades, no seam fringes, no fill.
    renderer::RenderSettings settings{RenderMode::FPlan};
    settings.fillHoles = false;
    settings.loneViewFill = false;
    settings.confidenceWeights = false;
    settings.confidenceFill = false;
    settings.agreementFill = false;
    settings.seamFill = false;
    auto photo = r->renderToPixels(camera, settings);
    auto cubic = r->renderToPixels(moved, settings);
    settings.bicubic = false;
    auto linear = r->renderToPixels(moved, settings);
    ASSERT_TRUE(photo.ok() && cubic.ok() && linear.ok());
    const int w = camera.width(), h = camera.height();
    ASSERT_EQ(photo->size(), size_t(w) * size_t(h) * 4);
    // Novel pixel x samples between photo texels x - 1 and x.
    auto at = [&](int x, int y, int c) { return double((*photo)[(size_t(y) * w + x) * 4 + c]); };
    auto covered = [&](const std::vector<uint8_t>& img, int x, int y) {
        return img[(size_t(y) * w + x) * 4 + 3] == 255;
    };
    int checked = 0, linearOff = 0, cubicOff = 0, textured = 0;
    double cubicSharper = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 2; x + 1 < w; ++x) {
            bool inside = covered(*linear, x, y) && covered(*cubic, x, y);
            for (int k = -2; k <= 1; ++k) inside = inside && covered(*photo, x + k, y);
            if (!inside) continue;
            for (int c = 0; c < 3; ++c) {
                const double mean = 0.5 * (at(x - 1, y, c) + at(x, y, c));
                const double kernel = std::clamp(
                    (9.0 * (at(x - 1, y, c) + at(x, y, c)) - at(x - 2, y, c) - at(x + 1, y, c)) /
                        16.0,
                    0.0, 255.0);
                const double l = (*linear)[(size_t(y) * w + x) * 4 + c];
                const double b = (*cubic)[(size_t(y) * w + x) * 4 + c];
                ++checked;
                if (std::abs(l - mean) > 1.5) ++linearOff;
                if (std::abs(b - kernel) > 1.5) ++cubicOff;
                if (std::abs(kernel - mean) >= 4.0) {
                    ++textured;
                    if (std::abs(b - kernel) < std::abs(b - mean)) ++cubicSharper;
                }
            }
        }
    std::printf("[ sampling ] %d channels checked: off the 2-tap mean %d (bilinear), off the "
                "(-1, 9, 9, -1) / 16 kernel %d (bicubic); where they differ by 4/255 or more "
                "(%d) the bicubic is nearer its kernel in %.1f %%\n",
                checked, linearOff, cubicOff, textured, 100.0 * cubicSharper / std::max(textured, 1));
    ASSERT_GT(checked, w * h);  // most of the view is covered
    EXPECT_LT(linearOff, checked / 100);
    EXPECT_LT(cubicOff, checked / 100);
    ASSERT_GT(textured, checked / 50);  // the photo has detail for the kernels to differ on
    EXPECT_GT(cubicSharper, 0.99 * textured);
}

TEST_F(RendererTest, GoldenImages) {
    auto r = open();
    ASSERT_TRUE(r);
    const bool update = std::getenv("TESSERA_UPDATE_GOLDEN") != nullptr;
    const fs::path goldenDir = fs::path(TESSERA_SOURCE_DIR) / "tests" / "renderer" / "golden";
    const fs::path outDir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "golden";
    constexpr size_t modes = renderer::kAllModes.size();
    for (size_t variant = 0; variant <= modes; ++variant) {
        // Each mode, then the selective mode with the label tint.
        const RenderMode mode = renderer::kAllModes[variant % modes];
        const bool tint = variant == modes;
        const ibr::Camera& c = r->testCameras()[0].camera;
        const ibr::Camera camera(c.intrinsics().scaled(160, 112), c.rotation(), c.translation());
        auto out = r->renderToPixels(camera, {mode, tint});
        ASSERT_TRUE(out.ok()) << out.error().message;
        const std::string name =
            std::string(renderer::modeName(mode)) + (tint ? "_tint" : "") + ".png";
        if (update) {
            writePng(goldenDir / name, 160, 112, *out);
            continue;
        }
        const Rgba golden = readPng(goldenDir / name);
        ASSERT_EQ(golden.pixels.size(), out->size()) << "missing golden " << goldenDir / name;
        std::vector<int> diffs;
        std::vector<uint8_t> diffImage(out->size(), 255);
        for (size_t i = 0; i < out->size(); ++i) {
            const int d = std::abs(int((*out)[i]) - int(golden.pixels[i]));
            diffs.push_back(d);
            if (i % 4 != 3) diffImage[i] = uint8_t(std::min(255, d * 8));
        }
        double mean = 0;
        for (int d : diffs) mean += d;
        mean /= double(diffs.size());
        std::sort(diffs.begin(), diffs.end());
        const int p99 = diffs[diffs.size() * 99 / 100];
        if (mean >= 2.0 || p99 >= 20) {
            writePng(outDir / ("actual_" + name), 160, 112, *out);
            writePng(outDir / ("diff_" + name), 160, 112, diffImage);
            ADD_FAILURE() << name << ": mean abs diff " << mean << ", p99 " << p99
                          << "; actual and diff written to " << outDir;
        }
    }
}

// The blend weighs fragments by their superpixel's photo-consistency (format 1.2,
// ibr::blendConfidence) unless told not to: the two blends differ where a less consistent
// superpixel yields, and neither is far from the ground truth on this clean capture.
TEST_F(RendererTest, ConfidenceWeightsChangeTheBlendOnly) {
    auto r = open();
    ASSERT_TRUE(r);
    size_t differing = 0, total = 0;
    for (const auto& test : r->testCameras()) {
        renderer::RenderSettings on, off;
        off.confidenceWeights = false;
        auto a = r->renderToPixels(test.camera, on);
        auto b = r->renderToPixels(test.camera, off);
        ASSERT_TRUE(a.ok() && b.ok());
        ASSERT_EQ(a->size(), b->size());
        for (size_t i = 0; i < a->size(); i += 4) {
            differing += (*a)[i] != (*b)[i] || (*a)[i + 1] != (*b)[i + 1] || (*a)[i + 2] != (*b)[i + 2];
            // Coverage is the layers', not the weights': the same pixels are holes.
            EXPECT_EQ((*a)[i + 3], (*b)[i + 3]);
        }
        total += a->size() / 4;
        const Rgba gt = readPng(capture().dir / "gt" / "images" / test.name);
        const double withConfidence = psnr(*a, gt.pixels), without = psnr(*b, gt.pixels);
        std::printf("[ psnr ] %-12s confidence %.2f dB, ULR weights only %.2f dB\n", test.name.c_str(),
                    withConfidence, without);
        EXPECT_GT(withConfidence, without - 1.0) << test.name;
    }
    EXPECT_GT(differing, 0u) << "the bake's photo-consistency did not reach the blend";
    EXPECT_LT(differing, total / 2);  // a reweighting, not a different picture
}

// Renders every test camera with `faded` and `drawn` (the same but for one translucency
// rule) and with `faded` unfilled: the two differ in a minority of the pixels, the fade costs
// at most 0.5 dB against the ground truth, and the unfilled render is the filled one with its
// holes left (binary coverage, the same colours). Returns the pixels that differ.
size_t expectFadesIntoTheFill(renderer::Renderer& r, const fs::path& captureDir,
                              renderer::RenderSettings faded, renderer::RenderSettings drawn, const char* what) {
    size_t differing = 0, total = 0;
    renderer::RenderSettings unfilled = faded;
    unfilled.fillHoles = false;
    for (const auto& test : r.testCameras()) {
        auto a = r.renderToPixels(test.camera, faded);
        auto b = r.renderToPixels(test.camera, drawn);
        auto c = r.renderToPixels(test.camera, unfilled);
        EXPECT_TRUE(a.ok() && b.ok() && c.ok());
        if (!(a.ok() && b.ok() && c.ok())) return 0;
        EXPECT_EQ(a->size(), b->size());
        EXPECT_EQ(a->size(), c->size());
        size_t holes = 0;
        for (size_t i = 0; i < a->size() && i < b->size() && i < c->size(); i += 4) {
            differing += (*a)[i] != (*b)[i] || (*a)[i + 1] != (*b)[i + 1] || (*a)[i + 2] != (*b)[i + 2];
            const uint8_t alpha = (*c)[i + 3];
            EXPECT_TRUE(alpha == 0 || alpha == 255) << what << " " << test.name << " pixel " << i / 4;
            if (alpha == 0) {
                ++holes;
                continue;
            }
            EXPECT_TRUE(std::equal(&(*c)[i], &(*c)[i + 4], &(*a)[i])) << what << " " << test.name << " pixel " << i / 4;
        }
        EXPECT_NEAR(double(holes) / double(a->size() / 4), r.lastStats().holeFraction, 1e-9);
        total += a->size() / 4;
        const Rgba gt = readPng(captureDir / "gt" / "images" / test.name);
        const double fadedPsnr = psnr(*a, gt.pixels), drawnPsnr = psnr(*b, gt.pixels);
        std::printf("[ psnr ] %-12s %s %.2f dB, drawn as they are %.2f dB\n", test.name.c_str(), what, fadedPsnr,
                    drawnPsnr);
        EXPECT_GT(fadedPsnr, drawnPsnr - 0.5) << what << " " << test.name;
    }
    EXPECT_LT(differing, total / 4) << what;
    return differing;
}

// A pixel that only inconsistent fragments cover fades into the hole fill by its confidence
// (RenderSettings::confidenceFill).
TEST_F(RendererTest, ConfidenceFillFadesOnlyInconsistentPixels) {
    auto r = open();
    ASSERT_TRUE(r);
    renderer::RenderSettings on, off;
    on.loneViewFill = off.loneViewFill = false;  // the one rule alone
    off.confidenceFill = false;
    EXPECT_GT(expectFadesIntoTheFill(*r, capture().dir, on, off, "confidence fill"), 0u)
        << "no pixel faded into the fill";
}

// With one layer every covered pixel is a surface one view alone draws: away from that view
// the lone view fill lets the fill (a local average of the same view's pixels) through, so
// the render is smoother than without it; at the view's own camera it is the same render
// (to a level).
TEST_F(RendererTest, LoneViewFillSmoothsOnlyAwayFromTheViewsCamera) {
    renderer::RendererOptions options;
    options.viewsPerFrame = 1;
    auto r = open(options);
    ASSERT_TRUE(r);
    renderer::RenderSettings on, off;
    off.loneViewFill = false;
    const ibr::Camera& own = r->views()[2].camera;
    auto a = r->renderToPixels(own, on), b = r->renderToPixels(own, off);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a->size(), b->size());
    int largest = 0;
    for (size_t i = 0; i < a->size(); ++i) largest = std::max(largest, std::abs(int((*a)[i]) - int((*b)[i])));
    // The penalty at a view's own camera is zero up to float rounding: a level at most.
    EXPECT_LE(largest, 1) << "the lone view fill changed a view at its own camera";
    const ibr::Camera& test = r->testCameras()[0].camera;
    auto c = r->renderToPixels(test, on);
    const double holesOn = r->lastStats().holeFraction;
    auto d = r->renderToPixels(test, off);
    const double holesOff = r->lastStats().holeFraction;
    ASSERT_TRUE(c.ok() && d.ok());
    const double smooth = gradientEnergy(*c, test.width(), test.height());
    const double sharp = gradientEnergy(*d, test.width(), test.height());
    std::printf("[ lone ] one layer at %s: gradient energy %.3g with the lone view fill, %.3g "
                "without\n",
                r->testCameras()[0].name.c_str(), smooth, sharp);
    EXPECT_LT(smooth, 0.9 * sharp);
    EXPECT_GT(holesOff, 0.0);
    EXPECT_EQ(holesOn, holesOff);  // a fade, never a hole
    // With the frame's usual layers: a fade of a minority of the pixels, at little cost
    // against the ground truth, and the unfilled render its filled one with the holes left.
    auto all = open();
    ASSERT_TRUE(all);
    renderer::RenderSettings faded, drawn;
    drawn.loneViewFill = false;
    EXPECT_GT(expectFadesIntoTheFill(*all, capture().dir, faded, drawn, "lone view fill"), 0u)
        << "no pixel faded into the fill";
}

// A pixel whose blended views disagree fades into the fill (RenderSettings::agreementFill),
// also without the bake's confidences. At the two-view blend: with three (the default) and
// without the confidences the rule fades more of this capture's pixels than the quarter the
// helper allows.
TEST_F(RendererTest, AgreementFillFadesOnlyWhereViewsDisagree) {
    auto r = open();
    ASSERT_TRUE(r);
    renderer::RenderSettings on, off;
    on.blendViews = off.blendViews = 2;
    on.confidenceWeights = off.confidenceWeights = false;
    off.agreementFill = false;
    EXPECT_GT(expectFadesIntoTheFill(*r, capture().dir, on, off, "agreement fill"), 0u)
        << "no pixel faded into the fill";
}

// Copies package `from` to `to` with its metadata edited by `edit` (the other chunks as
// stored).
void copyWithMetadata(const fs::path& from, const fs::path& to, const std::function<void(nlohmann::json&)>& edit) {
    auto reader = format::PackageReader::open(from);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    auto meta = reader->metadata();
    ASSERT_TRUE(meta.ok());
    edit(*meta);
    const auto& entries = reader->entries();
    auto stream = format::PackageStream::create(to, uint32_t(entries.size()), reader->viewCount());
    ASSERT_TRUE(stream.ok()) << stream.error().message;
    for (size_t i = 0; i < entries.size(); ++i) {
        format::EncodedChunk chunk;
        if (entries[i].type == uint32_t(format::ChunkType::Metadata)) {
            auto encoded = format::encodeMetadataChunk(*meta);
            ASSERT_TRUE(encoded.ok());
            chunk = std::move(encoded).value();
        } else {
            auto stored = reader->storedBytes(i);
            ASSERT_TRUE(stored.ok());
            chunk.entry = entries[i];
            chunk.stored.assign(stored->begin(), stored->end());
        }
        ASSERT_TRUE(stream->append(chunk).ok());
    }
    ASSERT_TRUE(stream->finish().ok());
}

// A photo taken brighter than the others: the bake finds its exposure, and the blend's
// agreement divides it out (RenderSettings::exposureAgreement), so where that view blends
// with the others they agree as the unbrightened photos do, and fewer pixels fade into the
// fill: the render keeps more detail, with the same holes.
TEST_F(RendererTest, ExposureKeepsABrighterPhotoAgreeingWithTheOthers) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "brighter";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(capture().dir, dir / "capture", fs::copy_options::recursive);
    const std::string brightened = "view_002.png";
    Rgba photo = readPng(dir / "capture" / "images" / brightened);
    ASSERT_FALSE(photo.pixels.empty());
    for (size_t i = 0; i < photo.pixels.size(); ++i)
        if (i % 4 != 3) photo.pixels[i] = uint8_t(std::min(255.0, std::round(photo.pixels[i] * 1.3)));
    writePng(dir / "capture" / "images" / brightened, photo.width, photo.height, photo.pixels);
    const fs::path package = dir / "scene.tpk";
    auto baked = baker::bakeCapture(dir / "capture", package, {});
    ASSERT_TRUE(baked.ok()) << baked.error().message;
    auto r = open({}, package);
    ASSERT_TRUE(r);
    for (const auto& v : r->views())
        for (float e : v.exposure) EXPECT_NEAR(e, v.name == brightened ? 1.3f : 1.0f, 0.05f) << v.name;
    renderer::RenderSettings on, off;
    off.exposureAgreement = false;
    size_t differing = 0;
    for (const auto& test : r->testCameras()) {
        auto a = r->renderToPixels(test.camera, on);
        const double holesOn = r->lastStats().holeFraction;
        auto b = r->renderToPixels(test.camera, off);
        const double holesOff = r->lastStats().holeFraction;
        ASSERT_TRUE(a.ok() && b.ok());
        for (size_t i = 0; i < a->size(); ++i) differing += (*a)[i] != (*b)[i];
        const double kept = gradientEnergy(*a, test.camera.width(), test.camera.height());
        const double faded = gradientEnergy(*b, test.camera.width(), test.camera.height());
        std::printf("[ exposure ] %s: gradient energy %.4g with the exposures divided out, %.4g without\n",
                    test.name.c_str(), kept, faded);
        EXPECT_GE(kept, faded) << test.name;
        EXPECT_EQ(holesOn, holesOff) << test.name;
    }
    EXPECT_GT(differing, 0u) << "dividing out the exposure changed no pixel";
    // Without the metadata (a package from before the bake estimated it) every view is 1.
    const fs::path none = dir / "none.tpk";
    copyWithMetadata(package, none, [](nlohmann::json& m) { m.erase("exposure"); });
    auto plain = open({}, none);
    ASSERT_TRUE(plain);
    for (const auto& v : plain->views()) EXPECT_EQ(v.exposure, (std::array<float, 3>{1.0f, 1.0f, 1.0f})) << v.name;
}

// Exposure metadata that is not one positive RGB triple per view is refused, naming the
// package and the problem.
TEST_F(RendererTest, BadExposureMetadataIsAnError) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "bad-exposure";
    fs::create_directories(dir);
    const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> cases = {
        {"short", [](nlohmann::json& m) { m["exposure"].erase(m["exposure"].size() - 1); }},
        {"not-a-list", [](nlohmann::json& m) { m["exposure"] = "bright"; }},
        {"negative", [](nlohmann::json& m) { m["exposure"][0][1] = -1.0; }},
        {"zero", [](nlohmann::json& m) { m["exposure"][1][0] = 0.0; }},
        {"huge", [](nlohmann::json& m) { m["exposure"][1][2] = 1e30; }},
        {"two-channels", [](nlohmann::json& m) { m["exposure"][0] = {1.0, 1.0}; }},
        {"text", [](nlohmann::json& m) { m["exposure"][0][0] = "1"; }},
    };
    for (const auto& [name, edit] : cases) {
        const fs::path bad = dir / (name + ".tpk");
        copyWithMetadata(capture().package, bad, edit);
        auto r = renderer::Renderer::open(device(), bad, {});
        ASSERT_FALSE(r.ok()) << name;
        EXPECT_NE(r.error().message.find(bad.string()), std::string::npos) << r.error().message;
        EXPECT_NE(r.error().message.find("exposure"), std::string::npos) << r.error().message;
    }
}

// The blend's visibility test (RenderSettings::visibilityTest) leaves out fragments that two
// other views see past, where the layers disagree on the surface: it changes some pixels, a
// minority, never which pixels are holes (some layer still covers them), and it costs at
// most 0.5 dB against the ground truth.
TEST_F(RendererTest, VisibilityTestLeavesOutWhatOtherViewsSeePast) {
    auto r = open();
    ASSERT_TRUE(r);
    renderer::RenderSettings on, off;
    off.visibilityTest = false;
    size_t differing = 0, total = 0;
    for (const auto& test : r->testCameras()) {
        auto a = r->renderToPixels(test.camera, on);
        auto b = r->renderToPixels(test.camera, off);
        ASSERT_TRUE(a.ok() && b.ok());
        ASSERT_EQ(a->size(), b->size());
        for (size_t i = 0; i < a->size(); i += 4) {
            differing += (*a)[i] != (*b)[i] || (*a)[i + 1] != (*b)[i + 1] || (*a)[i + 2] != (*b)[i + 2];
            EXPECT_EQ((*a)[i + 3] == 0, (*b)[i + 3] == 0) << test.name << " pixel " << i / 4;
        }
        total += a->size() / 4;
        const Rgba gt = readPng(capture().dir / "gt" / "images" / test.name);
        const double with = psnr(*a, gt.pixels), without = psnr(*b, gt.pixels);
        std::printf("[ psnr ] %-12s visibility test %.2f dB, without %.2f dB\n", test.name.c_str(), with,
                    without);
        EXPECT_GT(with, without - 0.5) << test.name;
    }
    std::printf("[ visibility ] %zu of %zu pixels changed\n", differing, total);
    EXPECT_GT(differing, 0u) << "the visibility test changed no pixel";
    EXPECT_LT(differing, total / 4);
}

// The seam fill (RenderSettings::seamFill) lets each superpixel also draw a fringe of its
// neighbours' pixels at its own surface: it only adds fragments, so no pixel becomes a hole,
// and it must close some (the cracks between a view's superpixels, and pixels of
// superpixels without depth next to drawn ones); where both renders cover a pixel most stay
// as they were, and the quality against the ground truth does not fall by more than 0.3 dB.
TEST_F(RendererTest, SeamFillClosesCracksAndOpensNoHole) {
    auto r = open();
    ASSERT_TRUE(r);
    renderer::RenderSettings on, off;
    on.fillHoles = off.fillHoles = false;
    off.seamFill = false;
    ASSERT_TRUE(on.seamFill) << "the seam fill is on by default";
    size_t closed = 0, changed = 0, both = 0;
    for (const auto& test : r->testCameras()) {
        auto a = r->renderToPixels(test.camera, on);
        auto b = r->renderToPixels(test.camera, off);
        ASSERT_TRUE(a.ok() && b.ok());
        ASSERT_EQ(a->size(), b->size());
        for (size_t i = 0; i < a->size(); i += 4) {
            const bool holeOn = (*a)[i + 3] == 0, holeOff = (*b)[i + 3] == 0;
            EXPECT_FALSE(holeOn && !holeOff) << test.name << " pixel " << i / 4 << " opened";
            closed += holeOff && !holeOn;
            if (holeOn || holeOff) continue;
            ++both;
            changed += (*a)[i] != (*b)[i] || (*a)[i + 1] != (*b)[i + 1] || (*a)[i + 2] != (*b)[i + 2];
        }
        renderer::RenderSettings filledOn, filledOff;
        filledOff.seamFill = false;
        auto fa = r->renderToPixels(test.camera, filledOn);
        auto fb = r->renderToPixels(test.camera, filledOff);
        ASSERT_TRUE(fa.ok() && fb.ok());
        const Rgba gt = readPng(capture().dir / "gt" / "images" / test.name);
        const double with = psnr(*fa, gt.pixels), without = psnr(*fb, gt.pixels);
        std::printf("[ psnr ] %-12s seam fill %.2f dB, without %.2f dB\n", test.name.c_str(), with, without);
        EXPECT_GT(with, without - 0.3) << test.name;
    }
    std::printf("[ seam fill ] %zu holes closed, %zu of %zu covered pixels changed\n", closed, changed, both);
    EXPECT_GT(closed, 0u) << "the seam fill closed no hole";
    EXPECT_LT(changed, both / 4);
}

// Non-blocking frames through a frame ring, as the viewer records them: validation clean.
// The frame's views weighed by what they add to the image's coverage (ibr/ViewCoverage.h):
// wide-angle cameras at the input views, two layers a frame, where the nearest views (the
// input view and its neighbour of the same pair) see only the middle of the image. Where the
// choice differs from the nearest views' it must leave fewer holes, and it must differ
// somewhere.
TEST_F(RendererTest, CoverageChoiceLeavesFewerHoles) {
    renderer::RendererOptions nearest, covering;
    nearest.viewsPerFrame = covering.viewsPerFrame = 2;
    nearest.coverageWeight = 0;
    // This rig's views come in pairs far apart (the median spacing is within a pair): by
    // default the neighbour in the pair always wins; a heavy weight lets coverage decide (at
    // 8 it changed one choice of the 12, and none once the bake stopped synthesising depth
    // for superpixels with a few real samples; at 16 it changes 4).
    covering.coverageWeight = 16;
    auto rn = open(nearest), rc = open(covering);
    ASSERT_TRUE(rn && rc);
    int differing = 0;
    for (const auto& view : rn->views())
        for (double zoom : {0.7, 0.5}) {
            const ibr::Camera& c = view.camera;
            ibr::Intrinsics k = c.intrinsics();
            k.fx *= zoom;
            k.fy *= zoom;
            const ibr::Camera camera(k, c.rotation(), c.translation());
            auto pn = rn->renderToPixels(camera, {RenderMode::Selective});
            auto pc = rc->renderToPixels(camera, {RenderMode::Selective});
            ASSERT_TRUE(pn.ok() && pc.ok());
            auto sn = rn->lastStats(), sc = rc->lastStats();
            auto setOf = [](std::array<int, renderer::kMaxViewsPerFrame> v) {
                std::sort(v.begin(), v.end());
                return v;
            };
            if (setOf(sn.viewsUsed) == setOf(sc.viewsUsed)) continue;  // the order may differ
            ++differing;
            std::printf("[ coverage ] %s, focal x %.1f: views %d,%d -> %d,%d, holes %.1f%% -> %.1f%%\n",
                        view.name.c_str(), zoom, sn.viewsUsed[0], sn.viewsUsed[1], sc.viewsUsed[0],
                        sc.viewsUsed[1], 100 * sn.holeFraction, 100 * sc.holeFraction);
            EXPECT_LT(sc.holeFraction, sn.holeFraction) << view.name << " focal x " << zoom;
        }
    EXPECT_GT(differing, 0);
}

TEST_F(RendererTest, FramesThroughRingAreValidationClean) {
    auto r = open();
    ASSERT_TRUE(r);
    auto ring = vk::FrameRing::create(device());
    ASSERT_TRUE(ring.ok());
    const ibr::Camera camera = r->testCameras()[1].camera;
    ASSERT_TRUE(r->waitForViews(camera).ok());
    for (int i = 0; i < 6; ++i) {
        auto frame = ring->begin();
        ASSERT_TRUE(frame.ok());
        renderer::RenderSettings s{renderer::kAllModes[size_t(i % 4)], i == 5, i != 4};
        auto status = r->recordFrame(frame->cmd, camera, s);
        ASSERT_TRUE(status.ok()) << status.error().message;
        ASSERT_TRUE(ring->submit().ok());
    }
    ASSERT_TRUE(ring->waitAll().ok());
    EXPECT_EQ(r->lastStats().residentViews, 4);
    // Read when the slot came round: some pixels of a novel view are holes, not most.
    const double holes = r->lastStats().holeFraction;
    EXPECT_GE(holes, 0.0);
    EXPECT_LT(holes, 0.5);
}

TEST_F(RendererTest, TinyBudgetAndCorruptView) {
    // About two views: a view's image and labels (8 bytes a pixel), quads and SWARP records.
    uint64_t viewBytes = 0;
    {
        auto all = open();
        ASSERT_TRUE(all);
        ASSERT_TRUE(all->renderToPixels(all->testCameras()[0].camera, {}).ok());
        ASSERT_GT(all->lastStats().residentViews, 0);
        viewBytes = all->lastStats().gpuBytesResident / uint64_t(all->lastStats().residentViews);
    }
    renderer::RendererOptions options;
    options.gpuBudgetBytes = 2 * viewBytes + (64 << 10);
    auto r = open(options);
    ASSERT_TRUE(r);
    auto out = r->renderToPixels(r->testCameras()[0].camera, {});
    ASSERT_TRUE(out.ok()) << out.error().message;
    EXPECT_LE(r->lastStats().residentViews, 2);
    EXPECT_GE(r->lastStats().residentViews, 1);
    size_t covered = 0;
    for (size_t i = 3; i < out->size(); i += 4) covered += (*out)[i] > 0;
    EXPECT_GT(covered, out->size() / 8);

    // A copy with one byte of view 1's image flipped: the frame that needs that view fails,
    // naming the package and the view (corrupt input is an error, never skipped).
    auto bytes = readFile(capture().package);
    ASSERT_TRUE(bytes.ok());
    auto reader = format::PackageReader::open(capture().package);
    ASSERT_TRUE(reader.ok());
    auto index = reader->find(format::ChunkType::ColourImage, 1);
    ASSERT_TRUE(index.has_value());
    const auto& entry = reader->entries()[*index];
    (*bytes)[entry.offset + entry.storedSize / 2] ^= std::byte{0x5a};
    const fs::path bad = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "corrupt.tpk";
    ASSERT_TRUE(writeFileAtomic(bad, *bytes).ok());
    auto broken = open({}, bad);
    ASSERT_TRUE(broken);
    auto frame = broken->renderToPixels(broken->views()[1].camera, {});
    ASSERT_FALSE(frame.ok());
    EXPECT_NE(frame.error().message.find("corrupt.tpk"), std::string::npos) << frame.error().message;
    EXPECT_NE(frame.error().message.find("view 1"), std::string::npos) << frame.error().message;
    ASSERT_EQ(broken->failedViews().size(), 1u);
    // And it stays an error: later frames do not quietly draw without it.
    EXPECT_FALSE(broken->renderToPixels(broken->views()[0].camera, {}).ok());
}

// A host budget too small for any view: decoded views not needed by the frame are dropped
// and decoded again when the walk comes back, and no pixel changes.
TEST_F(RendererTest, HostBudgetDropsDecodedViewsAndChangesNoPixel) {
    renderer::RendererOptions options;
    options.gpuBudgetBytes = 2 * 320 * 224 * 8 + (64 << 10);  // about two resident views
    options.viewsPerFrame = 1;
    auto roomy = open(options);
    options.hostBudgetBytes = 1;
    auto tight = open(options);
    ASSERT_TRUE(roomy && tight);
    const auto& views = roomy->views();
    ASSERT_EQ(views.size(), 6u);
    std::vector<size_t> walk{0, 1, 2, 3, 4, 5, 4, 3, 2, 1, 0};
    int mostDecoded = 0;
    for (size_t v : walk) {
        auto a = roomy->renderToPixels(views[v].camera, {});
        auto b = tight->renderToPixels(views[v].camera, {});
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_TRUE(*a == *b) << "view " << v << ": the host budget changed the picture";
        mostDecoded = std::max(mostDecoded, tight->lastStats().decodedViews);
        EXPECT_LE(tight->lastStats().hostBytesResident, roomy->lastStats().hostBytesResident);
    }
    // Held: at most the frame's view, the two the prefetch adds and two resident ones.
    EXPECT_LE(mostDecoded, 5);
    EXPECT_GT(roomy->lastStats().decodedViews, mostDecoded);
    EXPECT_LE(roomy->lastStats().viewsDecoded, 6u);      // each view once
    EXPECT_GT(tight->lastStats().viewsDecoded, 6u);      // dropped views decoded again
}

// Frame time per mode at 1280x720 (informational), on a device of its own without the
// validation layers (they would dominate the CPU time).
// Every mode renders a 1280x720 frame through the frame ring and reports what it drew, per
// label, as the mode implies. Frame times belong to `tessera-view --bench` (a benchmark, not a
// timed test); this only prints them.
TEST_F(RendererTest, EveryModeRenders720pAndCountsWhatItDrew) {
    vk::InstanceOptions io;
    io.validation = vk::Validation::Off;
    auto instance = vk::Instance::create(io);
    ASSERT_TRUE(instance.ok());
    auto dev = vk::Device::create(*instance, {});
    ASSERT_TRUE(dev.ok());
    vk::Device& d = **dev;
    {
        auto opened = renderer::Renderer::open(d, capture().package, {});
        ASSERT_TRUE(opened.ok());
        auto& r = *opened;
        const ibr::Camera& c = r->testCameras()[0].camera;
        const ibr::Camera camera(c.intrinsics().scaled(1280, 720), c.rotation(), c.translation());
        ASSERT_TRUE(r->waitForViews(camera).ok());
        auto ring = vk::FrameRing::create(d);
        ASSERT_TRUE(ring.ok());
        for (RenderMode mode : renderer::kAllModes) {
            // The ring's slots: the stats read back are of a frame that used this mode.
            for (size_t i = 0; i <= ring->framesInFlight(); ++i) {
                auto frame = ring->begin();
                ASSERT_TRUE(frame.ok());
                ASSERT_TRUE(r->recordFrame(frame->cmd, camera, {mode}).ok());
                ASSERT_TRUE(ring->submit().ok());
            }
            ASSERT_TRUE(ring->waitAll().ok());
            const auto s = r->lastStats();
            std::printf("[ 720p ] %-9s gpu layers %.2f blend %.2f fill %.2f total %.2f ms, "
                        "cpu warp solve %.2f record %.2f ms, drawn %u/%u/%u/%u\n",
                        renderer::modeName(mode), s.gpuLayersMs, s.gpuBlendMs,
                        s.gpuHoleFillMs, s.gpuTotalMs, s.cpuWarpSolveMs, s.cpuRecordMs,
                        s.superpixelsDrawn[0], s.superpixelsDrawn[1], s.superpixelsDrawn[2], s.superpixelsDrawn[3]);
            const auto& n = s.superpixelsDrawn;
            switch (mode) {
                case RenderMode::FPlan: EXPECT_GT(n[0], 0u); EXPECT_EQ(n[1] + n[2] + n[3], 0u); break;
                case RenderMode::Plan: EXPECT_GT(n[0] + n[1], 0u); EXPECT_EQ(n[2] + n[3], 0u); break;
                case RenderMode::SWarp: EXPECT_GT(n[2], 0u); EXPECT_EQ(n[0] + n[1] + n[3], 0u); break;
                case RenderMode::Mesh: EXPECT_GT(n[3], 0u); EXPECT_EQ(n[1] + n[2], 0u); break;
                case RenderMode::Selective:
                    EXPECT_GT(n[0], 0u);
                    EXPECT_GT(n[1], 0u);
                    EXPECT_GT(n[2], 0u);
                    break;
            }
            // Fragment counts (lavapipe has pipeline statistics): the blend's full-screen
            // triangle shades every pixel once (a few more for the rasteriser's blocks at the
            // edges), and every drawn layer shades something in its batches.
            if (!d.pipelineStatisticsEnabled()) continue;
            ASSERT_TRUE(s.fragmentsCounted);
            EXPECT_EQ(s.fragmentPixels, 1280u * 720u);
            EXPECT_EQ(s.fragmentLayers, 4);
            EXPECT_GE(s.blendFragments, s.fragmentPixels);
            EXPECT_LE(double(s.blendFragments), 1.05 * double(s.fragmentPixels));
            for (int i = 0; i < s.fragmentLayers; ++i) {
                const bool warped = mode == RenderMode::SWarp;
                EXPECT_GT(warped ? s.warpFragments[size_t(i)] : s.planarFragments[size_t(i)], 0u)
                    << renderer::modeName(mode) << " layer " << i;
                if (mode != RenderMode::Selective) {
                    EXPECT_EQ(warped ? s.planarFragments[size_t(i)] : s.warpFragments[size_t(i)], 0u)
                        << renderer::modeName(mode) << " layer " << i;
                }
            }
            EXPECT_EQ(s.planarFragments[4] + s.warpFragments[4], 0u);  // no fifth layer
        }
    }
    ASSERT_TRUE(d.waitIdle().ok());
}

}  // namespace

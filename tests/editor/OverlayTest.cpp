// Overlay colours: the label colours match the renderer's tint, blending, boundaries,
// per-label toggles, the alternative overlays and the statistics.
#include <gtest/gtest.h>

#include "tessera/editor/LabelShares.h"
#include "tessera/editor/Overlay.h"

namespace tessera::editor {
namespace {

using format::RenderLabel;

TEST(Overlay, LabelColoursAreTheRenderersTint) {
    // shaders/blend.frag kTint: (0.45, 0, 0), (0.85, 0.25, 0.25), (0.1, 0.3, 0.95).
    EXPECT_EQ(labelColour(RenderLabel::Fplan), (Rgb{115, 0, 0}));
    EXPECT_EQ(labelColour(RenderLabel::Plan), (Rgb{217, 64, 64}));
    EXPECT_EQ(labelColour(RenderLabel::Swarp), (Rgb{26, 77, 242}));
    EXPECT_EQ(blendChannel(100, 200, 0.0f), 100);
    EXPECT_EQ(blendChannel(100, 200, 1.0f), 200);
    EXPECT_EQ(blendChannel(100, 200, 0.5f), 150);
}

TEST(Overlay, ComposeTintsEachSuperpixelAndDrawsBoundaries) {
    // 4x2: superpixel 0 on the left two columns, 1 on the right two.
    format::LabelMap map{4, 2, {0, 0, 1, 1, 0, 0, 1, 1}};
    std::vector<uint8_t> image(4 * 2 * 4, 0);
    for (size_t i = 0; i < image.size(); i += 4) image[i] = image[i + 1] = image[i + 2] = 100;
    const std::vector<std::optional<Rgb>> colours{labelColour(RenderLabel::Plan), std::nullopt};
    const auto out = composeOverlay(image, map, colours, 0.5f, true);
    const auto px = [&](int x, int y) { return &out[size_t(y * 4 + x) * 4]; };
    EXPECT_EQ(px(0, 0)[0], blendChannel(100, 217, 0.5f));
    EXPECT_EQ(px(0, 1)[2], blendChannel(100, 64, 0.5f));
    EXPECT_EQ(px(1, 0)[0], 255);  // boundary (right neighbour is superpixel 1)
    EXPECT_EQ(px(2, 0)[0], 100);  // superpixel 1 is not tinted
    EXPECT_EQ(px(3, 1)[3], 255);
    const auto plain = composeOverlay(image, map, colours, 0.5f, false, std::vector<uint32_t>{1});
    EXPECT_EQ(plain[size_t(1) * 4], blendChannel(100, 217, 0.5f));  // no boundary drawn
    // Superpixel 1 (highlighted) has no boundary pixel of its own here: it stays plain.
    EXPECT_EQ(plain[size_t(2) * 4], 100);
}

TEST(Overlay, ToggledOffLabelsAndAlternativeOverlays) {
    format::SuperpixelRecord r{};
    r.realSamples = 32;
    r.flags = format::kSuperpixelHasPlane;
    r.likelihood[0].logPosterior = -5;
    r.likelihood[1].logPosterior = -1;
    r.likelihood[2].logPosterior = -3;
    r.likelihood[3].logPosterior = -3.4e38f;  // MESH impossible
    OverlaySettings s;
    s.showLabel[1] = false;
    EXPECT_FALSE(superpixelColour(s, RenderLabel::Plan, r).has_value());
    EXPECT_EQ(*superpixelColour(s, RenderLabel::Swarp, r), labelColour(RenderLabel::Swarp));
    s.kind = OverlayKind::RealSamples;
    EXPECT_EQ(*superpixelColour(s, RenderLabel::Plan, r), (Rgb{255, 255, 0}));
    r.realSamples = 0;
    EXPECT_EQ(*superpixelColour(s, RenderLabel::Plan, r), (Rgb{0, 0, 0}));
    s.kind = OverlayKind::Plannable;
    const Rgb yes = *superpixelColour(s, RenderLabel::Plan, r);
    s.kind = OverlayKind::SyntheticDepth;
    EXPECT_NE(*superpixelColour(s, RenderLabel::Plan, r), yes);  // has a plane, real depth
    EXPECT_DOUBLE_EQ(posteriorMargin(r), 2.0);
    s.kind = OverlayKind::Margin;
    EXPECT_EQ(*superpixelColour(s, RenderLabel::Plan, r), (Rgb{204, 51, 0}));
}

TEST(LabelShares, PerViewAndOverViews) {
    const LabelShares shares = computeLabelShares({{0, 0, 1, 2}, {2, 2, 2, 2}});
    ASSERT_EQ(shares.viewPercent.size(), 2u);
    EXPECT_DOUBLE_EQ(shares.viewPercent[0][0], 50.0);
    EXPECT_DOUBLE_EQ(shares.viewPercent[1][2], 100.0);
    EXPECT_DOUBLE_EQ(shares.meanPercent[2], 62.5);
    EXPECT_NEAR(shares.sdPercent[2], 53.033, 1e-3);  // sample sd of 25 and 100
    EXPECT_EQ(shares.totalCount[2], 5u);
}

}  // namespace
}  // namespace tessera::editor

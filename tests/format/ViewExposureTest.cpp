// The views' exposures in package metadata (format/ViewExposure.h), read as untrusted input.
#include <gtest/gtest.h>

#include <limits>

#include "tessera/format/ViewExposure.h"

using namespace tessera::format;

TEST(ViewExposure, ReadsOneTriplePerViewAndDefaultsToOne) {
    const nlohmann::json meta = {{"exposure", {{1.0, 1.25, 0.8}, {0.5, 2, 1}}}};
    auto e = viewExposures(meta, 2, "a.tpk");
    ASSERT_TRUE(e.ok()) << e.error().message;
    EXPECT_EQ((*e)[0], (ViewExposure{1.0f, 1.25f, 0.8f}));
    EXPECT_EQ((*e)[1], (ViewExposure{0.5f, 2.0f, 1.0f}));
    // No key (a package from before the bake estimated them): every view 1.
    auto none = viewExposures(nlohmann::json{{"views", {"a.jpg"}}}, 3, "a.tpk");
    ASSERT_TRUE(none.ok());
    ASSERT_EQ(none->size(), 3u);
    for (const auto& x : *none) EXPECT_EQ(x, (ViewExposure{1.0f, 1.0f, 1.0f}));
    // Metadata that is not an object says nothing of exposures either.
    EXPECT_TRUE(viewExposures(nlohmann::json::array(), 1, "a.tpk").ok());
}

TEST(ViewExposure, RefusesWhatIsNotAnExposureNamingThePackageAndView) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<std::pair<nlohmann::json, std::string>> bad = {
        {{{"exposure", {{1, 1, 1}}}}, "1 entries for 2 views"},
        {{{"exposure", "bright"}}, "0 entries for 2 views"},
        {{{"exposure", {{1, 1, 1}, {1, 1}}}}, "view 1"},
        {{{"exposure", {{1, 1, 1}, {1, "1", 1}}}}, "view 1"},
        {{{"exposure", {{1, -1, 1}, {1, 1, 1}}}}, "view 0"},
        {{{"exposure", {{1, 0, 1}, {1, 1, 1}}}}, "view 0"},
        {{{"exposure", {{1, 1, 1}, {1, 1, 1e30}}}}, "view 1"},
        {{{"exposure", {{1, 1, 1}, {1, 1, nan}}}}, "view 1"},
        {{{"exposure", {{1, 1, 1}, nullptr}}}, "view 1"},
    };
    for (const auto& [meta, what] : bad) {
        auto e = viewExposures(meta, 2, "scene.tpk");
        ASSERT_FALSE(e.ok()) << meta.dump();
        EXPECT_NE(e.error().message.find("scene.tpk"), std::string::npos) << e.error().message;
        EXPECT_NE(e.error().message.find("exposure"), std::string::npos) << e.error().message;
        EXPECT_NE(e.error().message.find(what), std::string::npos) << e.error().message;
    }
    // The limits are inclusive.
    EXPECT_TRUE(viewExposures({{"exposure", {{kMinExposure, kMaxExposure, 1}}}}, 1, "s.tpk").ok());
}

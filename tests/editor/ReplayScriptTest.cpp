// The replay script parser (editor/app/src/ReplayScript.h) on its own: events as written,
// and malformed scripts as errors naming the event (found by tests/fuzz/ReplayFuzz.cpp).
#include <gtest/gtest.h>

#include <limits>

#include "ReplayScript.h"

namespace tessera::edit {
namespace {

TEST(ReplayScript, ParsesEvents) {
    auto events = parseReplay(R"({"events": [
        {"wait": 3, "frame": 10},
        {"click": {"panel": "overlay", "image_px": [4, 5]}, "button": "right"},
        {"drag": {"from": {"screen": [1, 2]}, "to": {"screen": [3, 4]}, "steps": 2}},
        {"key": "ctrl+z", "hold": 2}]})",
                              "script.json");
    ASSERT_TRUE(events.ok()) << events.error().message;
    ASSERT_EQ(events->size(), 4u);
    EXPECT_EQ((*events)[0].kind, ReplayEvent::Kind::Wait);
    EXPECT_EQ((*events)[0].frames, 3);
    EXPECT_EQ((*events)[0].frame, 10);
    EXPECT_EQ((*events)[1].button, 1);
    EXPECT_EQ((*events)[1].target.point, Eigen::Vector2d(4, 5));
    EXPECT_EQ((*events)[2].steps, 2);
    EXPECT_TRUE((*events)[3].ctrl);
    EXPECT_EQ((*events)[3].frames, 2);
}

// A count too large for an int is clamped to the count's range, never converted unchecked
// (undefined behaviour, UBSan's float-cast-overflow), and a count that is not a number is an
// error naming the event.
TEST(ReplayScript, HugeCountsAreClampedNotOverflowed) {
    auto events = parseReplay(R"([{"wait": 1e300}, {"key": "a", "hold": -1e300},
                                  {"drag": {"from": {"screen": [0, 0]}, "to": {"screen": [1, 1]},
                                            "steps": 18446744073709551615}},
                                  {"move": {"screen": [0, 0]}, "frame": 1e20}])",
                              "huge.json");
    ASSERT_TRUE(events.ok()) << events.error().message;
    EXPECT_EQ((*events)[0].frames, 100000);
    EXPECT_EQ((*events)[1].frames, 1);
    EXPECT_EQ((*events)[2].steps, 1000);
    EXPECT_EQ((*events)[3].frame, std::numeric_limits<int>::max());

    auto text = parseReplay(R"([{"wait": 1}, {"wait": "soon"}])", "text.json");
    ASSERT_FALSE(text.ok());
    EXPECT_NE(text.error().message.find("text.json: event 1"), std::string::npos) << text.error().message;
}

TEST(ReplayScript, MalformedScriptsAreErrors) {
    for (const char* bad : {"", "{", "{\"events\": 3}", "[{\"move\": {}}]", "[{\"key\": \"hyper+q\"}]",
                            "[{\"click\": {\"panel\": \"inspector\", \"image_px\": [0, 0]}}]", "[7]"}) {
        auto events = parseReplay(bad, "bad.json");
        EXPECT_FALSE(events.ok()) << bad;
        if (!events.ok()) {
            EXPECT_EQ(events.error().message.rfind("bad.json", 0), 0u) << events.error().message;
        }
    }
}

}  // namespace
}  // namespace tessera::edit

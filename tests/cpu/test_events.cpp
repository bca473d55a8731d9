// Events scripts, key names and cursor mapping: what the headless tests and the window share.
#include <gtest/gtest.h>

#include <cmath>

#include "abinitio/Events.h"

using namespace abinitio;

TEST(Events, ParsesEveryActionWithModifiers) {
    std::vector<Event> events;
    std::string error;
    ASSERT_TRUE(
        ParseEvents("0.5 down 10 20 right shift\n0.6 move 30 40 # drag\n0.7 up 30 40;"
                    "1 wheel -2 ctrl; 1.5 key F shift\n2 key PageDown",
                    events, &error))
        << error;
    ASSERT_EQ(events.size(), 6u);
    EXPECT_EQ(events[0].type, EventType::Down);
    EXPECT_EQ(events[0].button, MouseRight);
    EXPECT_EQ(events[0].mods, ModShift);
    EXPECT_FLOAT_EQ(events[0].x, 10);
    EXPECT_FLOAT_EQ(events[0].y, 20);
    EXPECT_EQ(events[1].type, EventType::Move);
    EXPECT_EQ(events[2].type, EventType::Up);
    EXPECT_EQ(events[3].type, EventType::Wheel);
    EXPECT_FLOAT_EQ(events[3].spin, -2);
    EXPECT_EQ(events[3].mods, ModControl);
    EXPECT_EQ(events[4].key, 'F');
    EXPECT_EQ(events[4].mods, ModShift);
    EXPECT_DOUBLE_EQ(events[5].time, 2);
}

TEST(Events, SortsByTimeKeepingOrderOfTies) {
    std::vector<Event> events;
    ASSERT_TRUE(ParseEvents("2 key B; 1 key A; 2 key C", events, nullptr));
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].key, 'A');
    EXPECT_EQ(events[1].key, 'B');
    EXPECT_EQ(events[2].key, 'C');
}

TEST(Events, MalformedLinesNameTheLineAndProblem) {
    std::vector<Event> events;
    std::string error;
    EXPECT_FALSE(ParseEvents("0 key A\n\nx down 1 2", events, &error));
    EXPECT_NE(error.find("line 3"), std::string::npos) << error;
    EXPECT_FALSE(ParseEvents("1 jump 1 2", events, &error));
    EXPECT_NE(error.find("jump"), std::string::npos) << error;
    EXPECT_FALSE(ParseEvents("1 down 5", events, &error));
    EXPECT_NE(error.find("X Y"), std::string::npos) << error;
    EXPECT_FALSE(ParseEvents("1 key NoSuchKey", events, &error));
    EXPECT_NE(error.find("NoSuchKey"), std::string::npos) << error;
    EXPECT_FALSE(ParseEvents("1 down 5 5 sideways", events, &error));
    EXPECT_FALSE(ParseEvents("-1 key A", events, &error));
}

TEST(Events, LoadNamesAMissingFile) {
    std::vector<Event> events;
    std::string error;
    EXPECT_FALSE(LoadEvents("/nonexistent/script.txt", events, &error));
    EXPECT_NE(error.find("/nonexistent/script.txt"), std::string::npos) << error;
    EXPECT_TRUE(LoadEvents("0.5 key Tab", events, &error)) << error;
    ASSERT_EQ(events.size(), 1u);
}

TEST(Events, KeyNames) {
    EXPECT_EQ(KeyFromName("a"), 'A');
    EXPECT_EQ(KeyFromName("7"), '7');
    EXPECT_EQ(KeyFromName("F1"), Key::F1);
    EXPECT_EQ(KeyFromName("f12"), Key::F12);
    EXPECT_EQ(KeyFromName("Tab"), Key::Tab);
    EXPECT_EQ(KeyFromName("pageup"), 266);
    EXPECT_EQ(KeyFromName("F13"), -1);
    EXPECT_EQ(KeyFromName("nonsense"), -1);
}

// At a content scale of 1 the cursor maps to the same pixel with y flipped.
TEST(Events, CursorMapsToFramebufferAtScaleOne) {
    float x, y;
    CursorToFramebuffer(100, 30, 400, 300, 400, 300, x, y);
    EXPECT_FLOAT_EQ(x, 100);
    EXPECT_FLOAT_EQ(y, 270);
}

// On a HiDPI screen (content scale 2) the framebuffer has twice the window's pixels: a cursor
// position must land on the framebuffer pixel under it, not on the window coordinate.
TEST(Events, CursorMapsToFramebufferAtScaleTwo) {
    float x, y;
    CursorToFramebuffer(100, 30, 400, 300, 800, 600, x, y);
    EXPECT_FLOAT_EQ(x, 200);
    EXPECT_FLOAT_EQ(y, 540);
    CursorToFramebuffer(0, 0, 400, 300, 800, 600, x, y);  // top-left corner
    EXPECT_FLOAT_EQ(x, 0);
    EXPECT_FLOAT_EQ(y, 600);
    CursorToFramebuffer(5, 5, 0, 0, 0, 0, x, y);  // a minimised window must not divide by zero
    EXPECT_TRUE(std::isfinite(x) && std::isfinite(y));
}

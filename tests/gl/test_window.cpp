// The real window path: a GLFW window under Xvfb runs a demo for a few frames, and its
// screenshot must match the headless render of the same demo, size and time.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "Harness.h"
#include "Xvfb.h"

namespace abinitio::test {
namespace {

// Runs the tool's window on a fresh Xvfb with the arguments and returns its screenshot.
Image WindowScreenshot(const std::string &name, const std::string &args) {
    Image shot;
    if (!OnPath("Xvfb")) return shot;
    Xvfb server;
    if (!server.Start()) {
        ADD_FAILURE() << "cannot start Xvfb";
        return shot;
    }
    std::string file = OutputDir() + "/window-" + name + ".png", why;
    std::remove(file.c_str());
    std::string command = "DISPLAY=" + server.display + " " + ABINITIO_TOOL + " run " + args +
                          " --screenshot " + file + " > /dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    EXPECT_TRUE(ReadImage(file, shot, &why)) << why;
    return shot;
}

// The window's screenshot equals the headless render of the same demo, variant, size and time.
void ExpectSameAsHeadless(const Image &window, const std::string &id, const std::string &variant) {
    ASSERT_EQ(window.width, 200);
    ASSERT_EQ(window.height, 160);
    Image headless = Render(id, variant, window.width, window.height, 1);
    ImageDiff diff = CompareImages(window, headless, 8);
    EXPECT_LT(diff.failingFraction, 0.001) << "window screenshot differs from the headless render of " << id
                                           << ":" << variant << "; max " << diff.maxDifference;
}

TEST(Window, ScreenshotMatchesHeadlessRender) {
    if (!OnPath("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb), so no window can be tested";
    Image shot =
        WindowScreenshot("chessboard", "chessboard --variant checker --size 200x160 --frames 5 --time 1");
    ASSERT_FALSE(shot.Empty());
    ExpectSameAsHeadless(shot, "chessboard", "checker");
}

// PageUp/PageDown through a compatibility-profile demo and back (a second window is shown and
// hidden), then Tab: the window must survive and end on chessboard's first variant.
TEST(Window, AppKeysSwitchDemosAcrossProfiles) {
    if (!OnPath("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb), so no window can be tested";
    Image shot = WindowScreenshot("switch",
                                  "clear --size 200x160 --frames 12 --time 1 --events "
                                  "'0 key PageUp; 0 key PageUp; 0 key PageDown; 0 key PageDown; "
                                  "0 key PageDown; 0 key Tab'");
    ASSERT_FALSE(shot.Empty());
    ExpectSameAsHeadless(shot, "chessboard", "checker");
}

// H shows the help overlay: light text over the top of an otherwise all-green clear.
TEST(Window, HelpKeyShowsTheDemosKeysOnScreen) {
    if (!OnPath("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb), so no window can be tested";
    Image shot = WindowScreenshot("help", "clear --size 200x160 --frames 4 --time 1 --events '0 key H'");
    ASSERT_FALSE(shot.Empty());
    int notGreenTop = 0, notGreenBottom = 0;
    for (int y = 0; y < shot.height; y++)
        for (int x = 0; x < shot.width; x++)
            (y > shot.height - 40 ? notGreenTop : notGreenBottom) += !Near(Pixel(shot, x, y), 0, 255, 0, 0);
    EXPECT_GT(notGreenTop, 100) << "no help text at the top";
    EXPECT_EQ(notGreenBottom, 0) << "the help should cover only the top lines";
}

}  // namespace
}  // namespace abinitio::test

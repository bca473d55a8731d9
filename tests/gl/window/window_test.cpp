// The real window path: a GLFW window under Xvfb runs a demo for a few frames, and its
// screenshot must match the headless render of the same demo, size and time.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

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

// What a run of the interactive loop (no --frames) did: the CPU it used while settled, its frames.
struct InteractiveRun {
    double cpuFraction = -1;  // CPU seconds per second over the measured stretch (1 = a whole core)
    int frames = -1;          // from its "frames: N in T s" line
    double seconds = 0;
    Image shot;
};

// The process's user + system CPU time in seconds (all its threads: llvmpipe's too), from /proc.
double CpuSeconds(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(in, line);
    size_t end = line.rfind(')');  // the command name may hold spaces: count fields after it
    if (end == std::string::npos) return -1;
    std::istringstream fields(line.substr(end + 2));
    std::string field;
    long utime = -1, stime = -1;
    for (int i = 3; fields >> field; i++) {  // field 3 is the state; 14 utime, 15 stime
        if (i == 14) utime = std::stol(field);
        if (i == 15) stime = std::stol(field);
    }
    return utime < 0 || stime < 0 ? -1 : double(utime + stime) / double(sysconf(_SC_CLK_TCK));
}

// Runs 'abinitio run ARGS --seconds' on a fresh Xvfb: waits until the demo has started and drawn
// (settle), measures its CPU time over measure seconds, then lets it finish and reads what it printed.
InteractiveRun RunInteractive(const std::string &name, const std::string &args, double settle,
                              double measure) {
    InteractiveRun run;
    Xvfb server;
    if (!server.Start()) {
        ADD_FAILURE() << "cannot start Xvfb";
        return run;
    }
    std::string shot = OutputDir() + "/window-" + name + ".png",
                out = OutputDir() + "/window-" + name + ".txt";
    std::remove(shot.c_str());
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%.1f", settle + measure + 0.5);
    std::string command = "exec " + std::string(ABINITIO_TOOL) + " run " + args + " --seconds " + seconds +
                          " --screenshot " + shot + " > " + out;
    pid_t pid = fork();
    if (pid == 0) {
        setenv("DISPLAY", server.display.c_str(), 1);
        execl("/bin/sh", "sh", "-c", command.c_str(), (char *)nullptr);
        _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(settle));
    double before = CpuSeconds(pid);
    std::this_thread::sleep_for(std::chrono::duration<double>(measure));
    double after = CpuSeconds(pid);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
    if (before >= 0 && after >= 0) run.cpuFraction = (after - before) / measure;
    std::ifstream in(out);
    for (std::string line; std::getline(in, line);)
        if (std::sscanf(line.c_str(), "frames: %d in %lf s", &run.frames, &run.seconds) == 2) break;
    std::string why;
    EXPECT_TRUE(ReadImage(shot, run.shot, &why)) << why;
    return run;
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

// A still demo left in its window waits for events instead of redrawing: under 5% of a core (it was
// 85%), a handful of frames in all, and the picture still right.
TEST(Window, StillDemoIdlesWithoutDrawing) {
    if (!OnPath("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb), so no window can be tested";
    ASSERT_FALSE(FindDemo("gouraud-phong")->animates);
    InteractiveRun run = RunInteractive("idle", "gouraud-phong --size 200x160", 2, 3);
    EXPECT_GE(run.cpuFraction, 0);
    EXPECT_LT(run.cpuFraction, 0.05) << "a still window should sleep";
    EXPECT_GE(run.frames, 1);
    EXPECT_LE(run.frames, 6) << "a still picture needs drawing only when something changes";
    ASSERT_FALSE(run.shot.Empty());
    // The golden images' tolerance: the window's multisampled sphere edges differ a little from the FBO's.
    Image headless = Render("gouraud-phong", "", 200, 160, 1);
    EXPECT_LT(CompareImages(run.shot, headless, 16).failingFraction, 0.01) << "the still picture is wrong";
}

// An animated demo keeps drawing, at most at the display's rate (60 Hz under Xvfb, which has no vsync):
// many frames, but not the hundreds a second an unlimited loop draws, and its picture has moved on.
TEST(Window, AnimatedDemoAdvancesAtTheDisplayRate) {
    if (!OnPath("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb), so no window can be tested";
    ASSERT_TRUE(FindDemo("rotate-letter")->animates);
    InteractiveRun run = RunInteractive("animated", "rotate-letter --size 200x160", 1, 2);
    ASSERT_GT(run.seconds, 0);
    double fps = run.frames / run.seconds;
    EXPECT_GT(fps, 10) << run.frames << " frames in " << run.seconds << " s: the animation stalled";
    EXPECT_LT(fps, 130) << run.frames << " frames in " << run.seconds << " s: no frame limit";
    ASSERT_FALSE(run.shot.Empty());
    Image start = Render("rotate-letter", "", 200, 160, 0);
    EXPECT_GT(CompareImages(run.shot, start, 8).failingFraction, 0.01) << "the letter has not turned";
}

}  // namespace
}  // namespace abinitio::test

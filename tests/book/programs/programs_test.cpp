// The book's complete programs (book/programs/), built as printed, each run in a window on an Xvfb
// of the test's own: the window's pixels must show what the book says the program draws, and the
// program must end the way the book's code ends (a keystroke on stdin for ClearScreen v1, the
// window closed for the others) with no error printed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "XWindow.h"
#include "Xvfb.h"
#include "abinitio/Image.h"

namespace abinitio::test {
namespace {

using Clock = std::chrono::steady_clock;
using Check = std::function<std::string(const Image &)>;  // "" when the picture is right, else why not

// A pixel's channels.
struct Rgb {
    int r, g, b;
};
// The pixel at (x, y), y from the bottom.
Rgb PixelAt(const Image &image, int x, int y) {
    const uint8_t *p = image.At(x, y);
    return {p[0], p[1], p[2]};
}
// True when every channel of p is within tolerance of q's.
bool Near(Rgb p, Rgb q, int tolerance) {
    return std::abs(p.r - q.r) <= tolerance && std::abs(p.g - q.g) <= tolerance &&
           std::abs(p.b - q.b) <= tolerance;
}
// "(r, g, b)", for failure messages.
std::string Describe(Rgb p) {
    return "(" + std::to_string(p.r) + ", " + std::to_string(p.g) + ", " + std::to_string(p.b) + ")";
}

// What one run of a program gave.
struct ProgramRun {
    bool started = false;
    std::string why;      // "" when the last picture passed the check, else what was wrong
    Image picture;        // the window's last capture
    bool exited = false;  // ended by itself once told to (a keystroke, the window closed)
    int status = -1;      // its exit status, when it exited
    std::string output;   // what it printed
};

// The whole text of a file ("" if it is unreadable).
std::string ReadFile(const std::string &path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs program on a fresh Xvfb until its window (found by title) passes check, or for patience
// seconds once the window is viewable; then presses Enter on its stdin and closes its window,
// and waits (bounded) for it to exit. The last capture goes to the test output as name.png.
ProgramRun RunProgram(const std::string &name, const std::string &program, const std::string &title,
                      const Check &check, double patience) {
    ProgramRun run;
    Xvfb server;
    if (!server.Start("1024x768x24")) {  // the whole window on the screen, or X cannot read it
        run.why = "cannot start Xvfb";
        return run;
    }
    std::string outputDir = ABINITIO_TEST_OUTPUT_DIR, log = outputDir + "/" + name + ".log";
    std::system(("mkdir -p '" + outputDir + "'").c_str());
    int input[2];
    if (pipe(input) != 0) {
        run.why = "no pipe";
        return run;
    }
    signal(SIGPIPE, SIG_IGN);  // Enter, written to a program that has ended, must not end the test
    // Everything the child needs is made before fork (only async-signal-safe calls after it).
    std::vector<std::string> variables = {"DISPLAY=" + server.display};
    for (char **v = environ; *v; v++)
        if (std::strncmp(*v, "DISPLAY=", 8) != 0) variables.push_back(*v);
    std::vector<char *> environment;
    for (std::string &v : variables) environment.push_back(v.data());
    environment.push_back(nullptr);
    char *arguments[] = {const_cast<char *>(program.c_str()), nullptr};
    pid_t pid = fork();
    if (pid == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);  // a test that crashes leaves no program behind
        dup2(input[0], 0);
        close(input[0]);
        close(input[1]);
        int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, 1);
        dup2(out, 2);
        execve(program.c_str(), arguments, environment.data());
        _exit(127);
    }
    close(input[0]);
    run.started = pid > 0;

    XWindowClient x;
    unsigned long window = 0;
    int childStatus = 0;
    bool childGone = false;
    auto start = Clock::now(), viewable = Clock::time_point::max();
    run.why = "no window titled \"" + title + "\" appeared";
    while (run.started) {
        if (waitpid(pid, &childStatus, WNOHANG) == pid) {
            childGone = true;
            run.why = "the program ended before its window showed the picture";
            break;
        }
        auto now = Clock::now();
        double waited = std::chrono::duration<double>(now - start).count();
        if (waited > 60 || (viewable != Clock::time_point::max() &&
                            std::chrono::duration<double>(now - viewable).count() > patience))
            break;
        if (x.Open(server.display) && !window) window = x.Find(title);
        if (window) {
            if (viewable == Clock::time_point::max()) run.why = "its window was found but never viewable";
            Image picture = x.Capture(window);
            if (!picture.Empty()) {
                if (viewable == Clock::time_point::max()) viewable = now;
                run.picture = picture;
                run.why = check(picture);
                if (run.why.empty()) break;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }

    // End it as its user would: a keystroke for getchar, the window's close box for the event loop.
    [[maybe_unused]] ssize_t written = write(input[1], "\n", 1);  // fails if it has ended: no matter
    close(input[1]);
    x.Close(window);
    for (int i = 0; i < 300 && !childGone; i++) {  // up to 30 s on a loaded machine
        if (waitpid(pid, &childStatus, WNOHANG) == pid)
            childGone = true;
        else
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (!childGone && pid > 0) {
        kill(pid, SIGKILL);
        waitpid(pid, &childStatus, 0);
    } else if (pid > 0) {
        run.exited = WIFEXITED(childStatus);
        run.status = run.exited ? WEXITSTATUS(childStatus) : -1;
    }
    run.output = ReadFile(log);
    if (!run.picture.Empty()) WritePNG(outputDir + "/" + name + ".png", run.picture);
    return run;
}

// Sec. 2.2 and 2.3: "the entire screen" is one green quad — every pixel of the 300x300 window.
std::string AllGreen(const Image &picture) {
    if (picture.width != 300 || picture.height != 300)
        return "window is " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
               ", not 300x300";
    int wrong = 0;
    Rgb example{};
    for (int y = 0; y < picture.height; y++)
        for (int x = 0; x < picture.width; x++)
            if (!Near(PixelAt(picture, x, y), {0, 255, 0}, 8) && !wrong++) example = PixelAt(picture, x, y);
    if (wrong) return std::to_string(wrong) + " pixels are not green, e.g. " + Describe(example);
    return "";
}

// Sec. 4.3: on white, a triangle with corners (-.45, -.45), (.1, .45), (.75, 0), red, green and blue,
// the colours blended between them.
std::string ColorfulTriangle(const Image &picture) {
    if (picture.width != 600 || picture.height != 600)
        return "window is " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
               ", not 600x600";
    auto toPixel = [](float ndc) { return (ndc + 1) / 2 * 600; };
    float cornerX[3] = {toPixel(-.45f), toPixel(.1f), toPixel(.75f)};
    float cornerY[3] = {toPixel(-.45f), toPixel(.45f), toPixel(0)};
    float centerX = (cornerX[0] + cornerX[1] + cornerX[2]) / 3,
          centerY = (cornerY[0] + cornerY[1] + cornerY[2]) / 3;
    Rgb pure[3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    const char *names[3] = {"red", "green", "blue"};
    std::string why;
    for (int i = 0; i < 3; i++) {  // a tenth of the way in from each corner: nearly its pure colour
        int x = int(cornerX[i] + .1f * (centerX - cornerX[i])),
            y = int(cornerY[i] + .1f * (centerY - cornerY[i]));
        Rgb p = PixelAt(picture, x, y);
        if (!Near(p, pure[i], 40))
            why += std::string("near the ") + names[i] + " corner " + Describe(p) + "; ";
    }
    Rgb center = PixelAt(picture, int(centerX), int(centerY));
    if (!Near(center, {85, 85, 85}, 12)) why += "the middle is not an even blend: " + Describe(center) + "; ";
    // Outside the triangle is white: count the pixels that are not; about the triangle's area.
    double area = std::abs((cornerX[1] - cornerX[0]) * (cornerY[2] - cornerY[0]) -
                           (cornerX[2] - cornerX[0]) * (cornerY[1] - cornerY[0])) /
                  2;
    int notWhite = 0;
    for (int y = 0; y < picture.height; y++)
        for (int x = 0; x < picture.width; x++) notWhite += !Near(PixelAt(picture, x, y), {255, 255, 255}, 4);
    if (std::abs(notWhite - area) > 0.02 * area)
        why += std::to_string(notWhite) + " pixels are not white, the triangle covers " +
               std::to_string(int(area)) + "; ";
    return why;
}

// A program that prints "error" (GLFW, GLSL or GL errors, in the book's words) did not run cleanly.
void ExpectCleanRun(const ProgramRun &run) {
    EXPECT_TRUE(run.exited) << "it did not end when told to (killed)";
    EXPECT_EQ(run.status, 0);
    std::string lower = run.output;
    for (char &c : lower) c = char(std::tolower(c));
    EXPECT_EQ(lower.find("error"), std::string::npos) << "it printed:\n" << run.output;
}

// Skips the test, saying why, where no Xvfb can be started.
#define SKIP_WITHOUT_XVFB()                                                                               \
    if (!OnPath("Xvfb"))                                                                                  \
    GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb), so the book's programs cannot be run " \
                    "in a window"

const std::string programs = ABINITIO_BOOK_PROGRAMS_DIR;

// Sec. 2.2: OpenGL 1 (glBegin(GL_QUADS), glColor3d), drawn once; getchar() waits for a keystroke.
TEST(BookPrograms, ClearScreenV1FillsTheWindowGreen) {
    SKIP_WITHOUT_XVFB();
    ProgramRun run =
        RunProgram("book-02-ClearScreen-v1", programs + "/02-ClearScreen-v1", "Clear", AllGreen, 20);
    ASSERT_TRUE(run.started);
    EXPECT_EQ(run.why, "");
    ExpectCleanRun(run);
}

// Sec. 2.3: #version 130 shaders, a vertex buffer and GL_QUADS; the event loop ends when the window closes.
TEST(BookPrograms, ClearScreenV2FillsTheWindowGreen) {
    SKIP_WITHOUT_XVFB();
    ProgramRun run =
        RunProgram("book-02-ClearScreen-v2", programs + "/02-ClearScreen-v2", "Clear", AllGreen, 20);
    ASSERT_TRUE(run.started);
    EXPECT_EQ(run.why, "");
    ExpectCleanRun(run);
}

// Sec. 4.3: the colourful triangle; it prints the GL version first.
TEST(BookPrograms, ColorfulTriangleBlendsItsCornersOnWhite) {
    SKIP_WITHOUT_XVFB();
    ProgramRun run = RunProgram("book-04-ColorfulTriangle", programs + "/04-ColorfulTriangle", "Triangle",
                                ColorfulTriangle, 20);
    ASSERT_TRUE(run.started);
    EXPECT_EQ(run.why, "");
    ExpectCleanRun(run);
    EXPECT_NE(run.output.find("GL version: "), std::string::npos) << run.output;
}

// The checks can fail: a "Clear" window that is shown but never drawn into does not pass AllGreen.
TEST(BookPrograms, CheckFailsForAWindowThatDrawsNothing) {
    SKIP_WITHOUT_XVFB();
    ProgramRun run = RunProgram("book-nothing-drawn", ABINITIO_NOTHING_DRAWN, "Clear", AllGreen, 2);
    ASSERT_TRUE(run.started);
    ASSERT_FALSE(run.picture.Empty()) << "its window was never captured: " << run.why;
    EXPECT_NE(run.why, "") << "an undrawn window passed as the green square";
    ExpectCleanRun(run);
}

}  // namespace
}  // namespace abinitio::test

// Harness.h: what GL tests share — rendering a demo headless, reading pixels, and the
// PROBE_TEST macro, which also records that the demo has a probe (a registry test checks all do).
#pragma once
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "abinitio/Headless.h"
#include "abinitio/VecMat.h"

namespace abinitio::test {

// Ids of demos that have at least one probe test.
std::set<std::string> &ProbedDemos();
struct ProbeRegistrar {
    explicit ProbeRegistrar(const char *id) { ProbedDemos().insert(id); }
};

// A demo's picture and the Status() line it shows after the last frame.
struct Shown {
    Image image;
    std::string status;
};
// Renders a demo (samples: the MSAA samples, 0 for none) and reads its status; fails the test (and
// returns an empty image) on an error or any GL error.
Shown RenderWithStatus(const std::string &id, const std::string &variant = "", int width = 256,
                       int height = 256, double time = 0, const std::string &events = "", int samples = 4);
// Renders a demo's picture, as RenderWithStatus does.
Image Render(const std::string &id, const std::string &variant = "", int width = 256, int height = 256,
             double time = 0, const std::string &events = "");

// Makes the headless core context current with debug output on, the GL error queue drained and the
// error count zeroed, so that a test can end by checking GLErrorCount() == 0.
testing::AssertionResult CleanCoreContext();
// Draws program (its vertex shader makes a full-window quad from gl_VertexID, 4 vertices as a fan)
// into a width x height single-sampled target and reads the picture back.
Image DrawFullWindow(GLuint program, int width, int height);

// True if a headless context of this profile can be made here; otherwise *why says what is missing.
bool ProfileAvailable(Profile profile, std::string *why);

// A pixel as 0..255 channels, y from the bottom.
struct Rgb {
    int r, g, b;
};
Rgb Pixel(const Image &image, int x, int y);
// Sum of absolute channel differences between two pixels.
int Distance(Rgb a, Rgb b);
// True when every channel is within tolerance of (r, g, b).
bool Near(Rgb p, int r, int g, int b, int tolerance = 8);
// When a scripted drag presses, how many moves it makes on the way and how far apart in time.
struct DragTiming {
    double start = .05, step = .05;
    int moves = 4;
};
// An events script dragging from pixel a to pixel b: down at timing.start, timing.moves moves evenly
// along the way timing.step apart, up a step after the last (unless release is false); mods (e.g.
// "shift", "right") go on every event. By default: down at 0.05 s, four moves, up at 0.3 s.
std::string DragScript(vec2 a, vec2 b, const std::string &mods = "", bool release = true,
                       DragTiming timing = {});
// Mean absolute channel difference between two same-size images (0..255).
double MeanDifference(const Image &a, const Image &b);
// Where test output (diff images, failed renders) goes: $ABINITIO_TEST_OUTPUT or ./test-output.
std::string OutputDir();
// The shared folder beside the project (../shared), or "" if it is absent.
std::string SharedDir();

// A 16-byte buffer bound to target (GL_PIXEL_UNPACK_BUFFER or GL_PIXEL_PACK_BUFFER), as a caller might
// leave one bound, too small for any upload or read-back; unbound and deleted with the object.
class CallersPixelBuffer {
public:
    explicit CallersPixelBuffer(GLenum target);
    ~CallersPixelBuffer();
    CallersPixelBuffer(const CallersPixelBuffer &) = delete;
    CallersPixelBuffer &operator=(const CallersPixelBuffer &) = delete;
    // True while it is still the buffer bound to its target.
    bool StillBound() const;

private:
    GLenum target;
    GLuint buffer = 0;
};

}  // namespace abinitio::test

// Skips the current test, with the reason, when the demo needs a profile this driver lacks.
#define SKIP_UNLESS_DEMO_CAN_RUN(id)                                                                   \
    do {                                                                                               \
        std::string why_;                                                                              \
        const ::abinitio::DemoInfo *info_ = ::abinitio::FindDemo(id);                                  \
        if (info_ && !::abinitio::test::ProfileAvailable(info_->profile, &why_)) GTEST_SKIP() << why_; \
    } while (0)

// A probe test of a demo's picture: PROBE_TEST(chessboard, SquaresAlternate) { ... }
// (the id's dashes become underscores in the test name; give the real id as a string).
#define PROBE_TEST(DemoId, Name)                                                         \
    static ::abinitio::test::ProbeRegistrar probe_registrar_##Name##_##__LINE__(DemoId); \
    TEST(Probe, Name)

// Probes of tri-geo (sec 20.1): one triangle in, four out (the demo's primitive count, in its status)
// as three visible faces; the bipyramid exercise makes six and looks different.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 256;

PROBE_TEST("tri-geo", OneTriangleInFourOutAsThreeVisibleFaces) {
    Shown shown = RenderWithStatus("tri-geo", "", kSize, kSize, 1);
    // The demo's own GL_PRIMITIVES_GENERATED count, in its status.
    EXPECT_NE(shown.status.find("1 triangle in, 4 out"), std::string::npos) << shown.status;
    const Image &image = shown.image;
    ASSERT_FALSE(image.Empty());
    int green = 0, blue = 0, cyan = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            green += p.g > p.r + 50 && p.g > p.b + 50;
            blue += p.b > p.r + 50 && p.b > p.g + 50;
            cyan += p.g > p.r + 40 && p.b > p.r + 40 && std::abs(p.g - p.b) < 30;
        }
    printf("tri-geo faces: green %d blue %d cyan %d\n", green, blue, cyan);
    EXPECT_GT(green, 800) << "the green face is missing";
    EXPECT_GT(blue, 800) << "the blue face is missing";
    EXPECT_GT(cyan, 800) << "the cyan face is missing";
}

PROBE_TEST("tri-geo", BipyramidExerciseDiffersAndCountsSix) {
    Image tet = Render("tri-geo", "", kSize, kSize, 1);
    Shown bi = RenderWithStatus("tri-geo", "bipyramid", kSize, kSize, 1);
    ASSERT_FALSE(tet.Empty() || bi.image.Empty());
    EXPECT_NE(bi.status.find("1 triangle in, 6 out"), std::string::npos) << bi.status;
    // The corner text differs ("4 out" vs "6 out"): only the top rows.
    double diff = 0;
    for (int y = kSize - 30; y < kSize; y++)
        for (int x = 0; x < kSize; x++) diff += Distance(Pixel(tet, x, y), Pixel(bi.image, x, y));
    EXPECT_GT(diff, 500) << "the count in the corner did not change";
}

}  // namespace
}  // namespace abinitio::test

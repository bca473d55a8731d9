// Probes of normals-debug (sec 20.4): the normals stick out of the silhouette, O and N turn the
// lines off, and the vertex-normals variant shows vertex normals.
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

bool Yellow(Rgb p) { return p.r > 180 && p.g > 180 && p.b < 90; }
bool Green(Rgb p) { return p.g > 180 && p.r < 90 && p.b < 90; }
bool Magenta(Rgb p) { return p.r > 180 && p.b > 180 && p.g < 90; }
bool Backdrop(Rgb p) { return Near(p, 46, 51, 61, 6); }

PROBE_TEST("normals-debug", NormalsStickOutOfTheSilhouette) {
    Image image = Render("normals-debug", "", kSize, kSize, 1);
    Image surface = Render("normals-debug", "", kSize, kSize, 1, "0.1 key O; 0.1 key N");  // surface only
    Image vertex = Render("normals-debug", "vertex-normals", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty() || surface.Empty() || vertex.Empty());
    int outside = 0, greenOn = 0, yellowOn = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(image, x, y);
            bool off = Backdrop(Pixel(surface, x, y));
            outside += Yellow(p) && off;
            yellowOn += Yellow(p) && !off;
            greenOn += Green(p) && !off;
        }
    printf("normals-debug: yellow outside %d inside %d, green on surface %d\n", outside, yellowOn, greenOn);
    EXPECT_EQ(CountPixels(surface, Yellow) + CountPixels(surface, Green), 0)
        << "O and N did not turn the lines off";
    EXPECT_GT(outside, 80) << "no normals stick out past the silhouette";
    EXPECT_GT(yellowOn, 80);
    EXPECT_GT(greenOn, kSize * kSize / 50) << "no triangle outlines";
    EXPECT_EQ(CountPixels(image, Magenta), 0);
    EXPECT_GT(CountPixels(vertex, Magenta), 100) << "the vertex-normals variant shows no vertex normals";
}

}  // namespace
}  // namespace abinitio::test

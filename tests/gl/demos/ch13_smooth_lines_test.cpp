// Probes of chapter 13's smooth lines (demos/ch13_smooth_lines.cpp): coverage-blended lines leave
// partly covered pixels, aliased ones none, and super-sampled ones (key S) blend too, differently.
#include <string>

#include "AntialiasProbes.h"

namespace abinitio::test {
namespace {

using namespace antialias;

// Pixels of the cube region of a half that are neither background nor full white: partly covered.
int PartialLinePixels(const Image &image, int x0, int *lit) {
    int partial = 0;
    *lit = 0;
    for (int y = kBottom; y < kTop; y++)
        for (int x = x0 + 2; x < x0 + kHalf - 2; x++) {
            Rgb p = Pixel(image, x, y);
            if (Distance(p, kBackground) <= 6) continue;
            (*lit)++;
            if (!Near(p, 255, 255, 255, 6)) partial++;
        }
    return partial;
}

PROBE_TEST("smooth-lines", SmoothLinesHavePartialCoverage) {
    Image image = Render("smooth-lines", "", kSize, kSize, 1, NoMagnifiers());
    ASSERT_FALSE(image.Empty());
    int litLeft = 0, litRight = 0;
    int left = PartialLinePixels(image, 0, &litLeft), right = PartialLinePixels(image, kHalf, &litRight);
    EXPECT_GT(litLeft, 500) << "no aliased lines";
    EXPECT_EQ(left, 0) << "aliased lines have partly covered pixels";
    EXPECT_GT(right, litRight / 2) << "smooth lines are not coverage-blended";
    // S: super-sampled lines instead, blended too
    Image msaa = Render("smooth-lines", "", kSize, kSize, 1, NoMagnifiers("; 0.1 key S"));
    int lit = 0;
    EXPECT_GT(PartialLinePixels(msaa, kHalf, &lit), lit / 3);
    EXPECT_NE(Region(msaa, kHalf), Region(image, kHalf));
}

}  // namespace
}  // namespace abinitio::test

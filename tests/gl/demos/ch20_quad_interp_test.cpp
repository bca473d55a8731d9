// Probes of quad-interp (sec 20.3): two triangles crease along the diagonal, the bilinear quad does
// not; the textured variant shows the texture.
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

double Luma(Rgb p) { return .3 * p.r + .59 * p.g + .11 * p.b; }

// Largest |second difference| of brightness along rows, over pixels of [x0, x1) whose neighbours
// (11 wide, 5 high) are all clearly quad, not background or its antialiased edge, and how many exceed 3.
std::pair<double, int> Kinks(const Image &image, int x0, int x1) {
    auto inQuad = [&](int x, int y) {
        for (int dy = -2; dy <= 2; dy++)
            for (int dx = -5; dx <= 5; dx++)
                if (Distance(Pixel(image, x + dx, y + dy), {46, 51, 61}) < 20) return false;
        return true;
    };
    double worst = 0;
    int n = 0;
    for (int y = 3; y < image.height - 3; y++)
        for (int x = std::max(x0, 6); x < std::min(x1, image.width - 6); x++) {
            if (!inQuad(x, y)) continue;
            // across two pixels, so the 8-bit rounding of a smooth gradient stays small
            double s = std::fabs(Luma(Pixel(image, x - 2, y)) - 2 * Luma(Pixel(image, x, y)) +
                                 Luma(Pixel(image, x + 2, y)));
            worst = std::max(worst, s);
            n += s > 3;
        }
    return {worst, n};
}

PROBE_TEST("quad-interp", TwoTrianglesCreaseAlongTheDiagonalBilinearDoesNot) {
    Image image = Render("quad-interp", "", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    auto [splitWorst, splitKinks] = Kinks(image, 0, kSize / 2);
    auto [bilinearWorst, bilinearKinks] = Kinks(image, kSize / 2, kSize);
    printf("quad-interp: split worst %.1f kinks %d; bilinear worst %.1f kinks %d\n", splitWorst, splitKinks,
           bilinearWorst, bilinearKinks);
    EXPECT_GT(splitKinks, 40) << "no crease along the two-triangle diagonal";
    EXPECT_LT(bilinearKinks, splitKinks / 8) << "the bilinear quad has a crease too";
    EXPECT_GT(splitWorst, 2 * bilinearWorst);
    // Both halves are the same quad: similar brightness overall.
    Image textured = Render("quad-interp", "textured", kSize, kSize, 1);
    ASSERT_FALSE(textured.Empty());
    EXPECT_GT(MeanDifference(image, textured), 5) << "the textured variant shows no texture";
}

}  // namespace
}  // namespace abinitio::test

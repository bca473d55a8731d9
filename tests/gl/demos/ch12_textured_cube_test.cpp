// Probes of textured-cube (sec 12.4, figure 12-8): highlights tinted red, green and blue by the three
// lights, on the textured and on the white cube; the texture variant is textured.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "probes/Texels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;

PROBE_TEST("textured-cube", CubeHighlightsTintedByEachLight) {
    Image both = Render("textured-cube", "", kSize, kSize);
    Image texture = Render("textured-cube", "texture", kSize, kSize);
    Image highlights = Render("textured-cube", "highlights", kSize, kSize);
    ASSERT_FALSE(both.Empty() || texture.Empty() || highlights.Empty());
    // What the highlights add to the textured cube, per channel: one channel up, the others not.
    int tinted[3] = {0, 0, 0}, white = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb a = Pixel(both, x, y), b = Pixel(texture, x, y);
            int d[3] = {a.r - b.r, a.g - b.g, a.b - b.b};
            for (int c = 0; c < 3; c++) tinted[c] += d[c] > 50 && d[(c + 1) % 3] < 12 && d[(c + 2) % 3] < 12;
            white += d[0] > 40 && d[1] > 40 && d[2] > 40;
        }
    std::printf("highlight pixels: red %d, green %d, blue %d, white %d\n", tinted[0], tinted[1], tinted[2],
                white);
    for (int c = 0; c < 3; c++) EXPECT_GT(tinted[c], 150) << "no highlight of light colour " << c;
    EXPECT_LT(white, 50) << "white highlights: the lights should be coloured";
    // On the white cube the highlights tint it too, and the texture variant has texture detail.
    int tintedWhite[3] = {0, 0, 0};
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            Rgb p = Pixel(highlights, x, y);
            int v[3] = {p.r, p.g, p.b};
            for (int c = 0; c < 3; c++)
                tintedWhite[c] += v[c] > v[(c + 1) % 3] + 40 && v[c] > v[(c + 2) % 3] + 40 && v[c] > 150;
        }
    for (int c = 0; c < 3; c++) EXPECT_GT(tintedWhite[c], 150) << "white cube: no highlight of colour " << c;
    EXPECT_GT(Busyness(texture), 2 * Busyness(highlights)) << "the texture variant is not textured";
}

}  // namespace
}  // namespace abinitio::test

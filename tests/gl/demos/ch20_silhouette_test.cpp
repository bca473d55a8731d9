// Probes of silhouette (sec 20.2 and its exercise): the lines trace the outline, not the interior;
// lines-only shows the silhouette edges alone.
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
bool Dark(Rgb p) { return std::max({p.r, p.g, p.b}) < 70; }
bool Blue(Rgb p) { return p.b > p.r + 60 && p.b > 120; }

bool Background95(Rgb p) { return Near(p, 242, 242, 237, 6); }

PROBE_TEST("silhouette", LinesTraceTheOutlineNotTheInterior) {
    Image image = Render("silhouette", "", kSize, kSize, 1);
    Image only = Render("silhouette", "lines-only", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty() || only.Empty());
    int line = 0, nearOutline = 0, boundary = 0, traced = 0, cow = 0;
    for (int y = 1; y < kSize - 1; y++)
        for (int x = 1; x < kSize - 1; x++) {
            Rgb p = Pixel(image, x, y);
            if (Background95(p)) continue;
            cow++;
            if (Dark(p)) {
                line++;
                nearOutline += DistanceTo(image, x, y, 6, Background95) <= 6;
            }
            if (DistanceTo(image, x, y, 1, Background95) == 1) {  // on the outline of the whole figure
                boundary++;
                traced += DistanceTo(image, x, y, 1, Dark) <= 1;  // the line's own edge is blended
            }
        }
    printf("silhouette: cow %d line %d nearOutline %d boundary %d traced %d\n", cow, line, nearOutline,
           boundary, traced);
    EXPECT_GT(cow, kSize * kSize / 8);
    EXPECT_GT(line, 300);
    EXPECT_GT(traced, boundary * 9 / 10) << "the outline is not traced";
    EXPECT_GT(nearOutline, line * 2 / 3) << "lines run across the interior";
    EXPECT_LT(line, cow / 5) << "too much of the cow is line";
    // Lines only: the same lines over the background, no shaded surface.
    int shaded = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) shaded += Blue(Pixel(only, x, y));
    EXPECT_EQ(shaded, 0);
    EXPECT_GT(CountPixels(only, Dark), line / 2);  // (line also counts the darkest shading)
}

}  // namespace
}  // namespace abinitio::test

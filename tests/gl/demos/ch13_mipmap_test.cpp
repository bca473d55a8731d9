// Probes of chapter 13's mipmaps (demos/ch13_mipmap.cpp): the mipmapped floor turns even grey far
// away where nearest filtering flickers black and white, and all three filters agree near the eye;
// F shows one filter across the whole window.
#include <algorithm>
#include <cmath>

#include "../Harness.h"
#include "kit/MipmapScene.h"
#include "probes/Geometry.h"

namespace abinitio::test {
namespace {

// The demo's sky (kit/MipmapScene.h).
const Rgb kSky = probes::ToRgb(kit::mipmap_scene::kSky);  // (115, 153, 204)

// Mean and standard deviation of grey levels in rows y1..y2 of columns x1..x2.
void Stats(const Image &image, int x1, int x2, int y1, int y2, double &mean, double &sd) {
    double s = 0, s2 = 0;
    int n = 0;
    for (int y = y1; y <= y2; y++)
        for (int x = x1; x <= x2; x++) {
            Rgb p = Pixel(image, x, y);
            double g = (p.r + p.g + p.b) / 3.0;
            s += g, s2 += g * g, n++;
        }
    mean = s / n;
    sd = std::sqrt(std::max(0.0, s2 / n - mean * mean));
}

// The highest floor row (below the sky) in column x.
int FloorTop(const Image &image, int x) {
    for (int y = image.height - 1; y >= 0; y--)
        if (Distance(Pixel(image, x, y), kSky) > 12 && y < image.height - 40) return y;
    return -1;
}

PROBE_TEST("mipmap", MipmapFarAwayIsEvenGrey) {
    const int w = 600, h = 400, panel = w / 3;
    Image image = Render("mipmap", "", w, h, 1);
    ASSERT_FALSE(image.Empty());
    double farSd[3], nearSd[3], mean;
    for (int i = 0; i < 3; i++) {
        int x1 = i * panel + 6, x2 = (i + 1) * panel - 6, top = FloorTop(image, i * panel + panel / 2);
        ASSERT_GT(top, h / 2) << "no horizon in panel " << i;
        Stats(image, x1, x2, top - 20, top - 4, mean, farSd[i]);
        if (i == 2) {
            EXPECT_NEAR(mean, 127, 20) << "the far mipmapped floor is not mid grey";
        }
        Stats(image, x1, x2, 0, 40, mean, nearSd[i]);
    }
    EXPECT_GT(farSd[0], 60) << "nearest filtering should alias (black and white) far away";
    EXPECT_LT(farSd[2], 12) << "the mipmapped floor should be an even grey far away";
    EXPECT_GT(farSd[1], 2 * farSd[2]) << "bilinear is still aliased far away";
    // near the eye the squares are big: every filter shows them
    for (int i = 0; i < 3; i++) EXPECT_GT(nearSd[i], 80) << "panel " << i;
}

PROBE_TEST("mipmap", MipmapKeyShowsOneFilter) {
    // F once: nearest across the whole window, so the right third flickers too
    Image image = Render("mipmap", "", 600, 400, 1, "0.1 key F");
    ASSERT_FALSE(image.Empty());
    int top = FloorTop(image, 500);
    double mean, sd;
    Stats(image, 406, 594, top - 20, top - 4, mean, sd);
    EXPECT_GT(sd, 60);
}

}  // namespace
}  // namespace abinitio::test

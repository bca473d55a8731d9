// Probes of gouraud-phong (figure 10-5, sec 10.1): the two spheres have the same silhouette, and the
// Phong highlight is brighter and rounder than the Gouraud one.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "Harness.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kHalf = 300;  // each sphere's viewport is kHalf x kHalf

// The region of one sphere: its pixels, its brightest value, and the pixels near that brightness.
struct SphereHalf {
    std::vector<bool> covered;  // per pixel of the half: not background
    float maxLuminance = 0;
    int coveredCount = 0;
    // Of the pixels at least 90% as bright as the brightest: count, and how much of the disk about
    // their centroid through the farthest of them they fill (1 for a disk, less for a polygon or streak).
    int highlightCount = 0;
    float roundness = 0;
};

SphereHalf MeasureSphere(const Image &image, int x0) {
    SphereHalf s;
    Rgb background = Pixel(image, x0 + 2, 2);
    s.covered.resize(kHalf * kHalf);
    for (int y = 0; y < kHalf; y++)
        for (int x = 0; x < kHalf; x++) {
            Rgb p = Pixel(image, x0 + x, y);
            bool c = Distance(p, background) > 6;
            s.covered[y * kHalf + x] = c;
            s.coveredCount += c;
            if (c) s.maxLuminance = std::max(s.maxLuminance, Luminance(p));
        }
    std::vector<vec2> bright;
    for (int y = 0; y < kHalf; y++)
        for (int x = 0; x < kHalf; x++)
            if (Luminance(Pixel(image, x0 + x, y)) >= .9f * s.maxLuminance)
                bright.push_back(vec2(x + .5f, y + .5f));
    s.highlightCount = int(bright.size());
    vec2 centroid(0, 0);
    for (vec2 p : bright) centroid = centroid + p * (1.f / bright.size());
    float r = 0;
    for (vec2 p : bright) r = std::max(r, length(p - centroid));
    s.roundness = float(bright.size()) / (Pi * (r + .5f) * (r + .5f));
    return s;
}

PROBE_TEST("gouraud-phong", GouraudPhongSameSilhouette) {
    Image image = Render("gouraud-phong", "", 2 * kHalf, kHalf);
    ASSERT_FALSE(image.Empty());
    SphereHalf gouraud = MeasureSphere(image, 0), phong = MeasureSphere(image, kHalf);
    EXPECT_GT(gouraud.coveredCount, kHalf * kHalf / 3) << "the sphere is too small";
    int differ = 0;
    for (int i = 0; i < kHalf * kHalf; i++) differ += gouraud.covered[i] != phong.covered[i];
    EXPECT_LT(differ, gouraud.coveredCount / 500) << "the spheres' outlines differ: not the same resolution";
}

PROBE_TEST("gouraud-phong", PhongHighlightBrighterAndRounder) {
    Image image = Render("gouraud-phong", "", 2 * kHalf, kHalf);
    ASSERT_FALSE(image.Empty());
    SphereHalf gouraud = MeasureSphere(image, 0), phong = MeasureSphere(image, kHalf);
    std::printf("Gouraud: max %.0f, %d bright pixels, roundness %.2f; Phong: max %.0f, %d, %.2f\n",
                gouraud.maxLuminance, gouraud.highlightCount, gouraud.roundness, phong.maxLuminance,
                phong.highlightCount, phong.roundness);
    EXPECT_GT(phong.maxLuminance, gouraud.maxLuminance + 20) << "the Phong highlight is not brighter";
    EXPECT_GT(phong.highlightCount, 10) << "no Phong highlight";
    EXPECT_GT(phong.roundness, .6f) << "the Phong highlight is not round";
    EXPECT_GT(phong.roundness, gouraud.roundness + .15f)
        << "the Phong highlight is not rounder than the Gouraud one";
}

}  // namespace
}  // namespace abinitio::test

// Probes of chapter 14 (bump-quad): the bump-mapped quad's shading varies over its waves where the
// flat one is smooth; the normals variant shows the normal map ((128, 128, 255) where flat, reds and
// greens off it on the waves); dragging the light's disk from the right to the left (the Mover) makes
// the wave slopes that face left brighter than those that face right, the reverse of before, and
// moves the bright side of the quad with it.
#include <cmath>
#include <string>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/BumpQuadScene.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
using namespace abinitio::kit::bump_quad_scene;

// The demo's light, and the same mirrored to the left.
const vec3 kLight = kLightStart, kLightLeft(-kLightStart.x, kLightStart.y, kLightStart.z);

// The demo's camera, made as the demo makes it (built 1x1, then resized).
Camera DemoCamera() {
    Camera camera = StartCamera();
    camera.Resize(kSize, kSize);
    return camera;
}
// The pixel of quad point (u, v) in 0..1 (the quad spans -1..1 in z = 0).
vec2 QuadPixel(float u, float v) {
    return ScreenPoint(vec3(2 * u - 1, 2 * v - 1, 0), DemoCamera().fullview, kSize, kSize);
}
vec2 LightPixel(vec3 p) { return ScreenPoint(p, DemoCamera().fullview, kSize, kSize); }

int Brightness(Rgb p) { return p.r + p.g + p.b; }
bool IsDisk(Rgb p) { return p.r > 150 && p.g < 90 && p.b < 90; }

// Standard deviation of brightness in a square of side 2r about pixel c.
double LocalSd(const Image &image, vec2 c, int r) {
    double s = 0, s2 = 0;
    int n = 0;
    for (int y = int(c.y) - r; y <= int(c.y) + r; y++)
        for (int x = int(c.x) - r; x <= int(c.x) + r; x++) {
            double b = Brightness(Pixel(image, x, y));
            s += b, s2 += b * b, n++;
        }
    double mean = s / n;
    return std::sqrt(std::max(0.0, s2 / n - mean * mean));
}

// Mean brightness change from a pixel to its right and upper neighbours in a square of side 2r about
// c: large over shaded bumps, small over a smooth gradient.
double Roughness(const Image &image, vec2 c, int r) {
    double s = 0;
    int n = 0;
    for (int y = int(c.y) - r; y <= int(c.y) + r; y++)
        for (int x = int(c.x) - r; x <= int(c.x) + r; x++) {
            int b = Brightness(Pixel(image, x, y));
            s += std::abs(Brightness(Pixel(image, x + 1, y)) - b) +
                 std::abs(Brightness(Pixel(image, x, y + 1)) - b);
            n++;
        }
    return s / n;
}

PROBE_TEST("bump-quad", BumpQuadWavesShadeOnlyWhenBumped) {
    Image bumped = Render("bump-quad", "", kSize, kSize, 1),
          flat = Render("bump-quad", "flat", kSize, kSize, 1);
    ASSERT_FALSE(bumped.Empty());
    ASSERT_FALSE(flat.Empty());
    // about the first wave centre (uv .37, .6)
    vec2 c = QuadPixel(.37f, .6f);
    double roughBumped = Roughness(bumped, c, 25), roughFlat = Roughness(flat, c, 25);
    EXPECT_GT(roughBumped, 15) << "no shading variation on the bump-mapped waves";
    EXPECT_LT(roughFlat, 5) << "the flat quad should shade smoothly";
    EXPECT_GT(LocalSd(bumped, c, 25), 2 * LocalSd(flat, c, 25));
    EXPECT_GT(MeanDifference(bumped, flat), 2);
    // the flat corners are alike in both (the bump map is flat there)
    vec2 corner = QuadPixel(.06f, .06f);
    EXPECT_LT(
        Distance(Pixel(bumped, int(corner.x), int(corner.y)), Pixel(flat, int(corner.x), int(corner.y))), 12);
}

PROBE_TEST("bump-quad", BumpQuadNormalsVariantShowsTheNormalMap) {
    Image image = Render("bump-quad", "normals", kSize, kSize, 1);
    ASSERT_FALSE(image.Empty());
    for (vec2 uv : {vec2(.05f, .05f), vec2(.95f, .05f), vec2(.05f, .95f), vec2(.95f, .95f)}) {
        vec2 p = QuadPixel(uv.x, uv.y);
        Rgb c = Pixel(image, int(p.x), int(p.y));
        EXPECT_TRUE(Near(c, 128, 128, 255, 4))
            << "flat corner " << uv.x << "," << uv.y << ": " << c.r << " " << c.g << " " << c.b;
    }
    // on the waves the normals tilt both ways in x and y: reds and greens well above and below 128
    int minR = 255, maxR = 0, minG = 255, maxG = 0;
    vec2 c = QuadPixel(.37f, .6f);
    for (int y = int(c.y) - 25; y <= int(c.y) + 25; y++)
        for (int x = int(c.x) - 25; x <= int(c.x) + 25; x++) {
            Rgb p = Pixel(image, x, y);
            minR = std::min(minR, p.r), maxR = std::max(maxR, p.r);
            minG = std::min(minG, p.g), maxG = std::max(maxG, p.g);
        }
    EXPECT_LT(minR, 80);
    EXPECT_GT(maxR, 176);
    EXPECT_LT(minG, 80);
    EXPECT_GT(maxG, 176);
}

// Mean brightness of the wave pixels whose normal (from the normals variant) faces +x, minus those
// facing -x; and the means of the quad's left and right halves.
struct Sides {
    double facingRight = 0, facingLeft = 0, leftHalf = 0, rightHalf = 0;
};
Sides Measure(const Image &shaded, const Image &normals) {
    Sides s;
    int nr = 0, nl = 0, nlh = 0, nrh = 0;
    vec2 lo = QuadPixel(.02f, .02f), hi = QuadPixel(.98f, .98f), mid = QuadPixel(.5f, .5f);
    for (int y = int(lo.y); y <= int(hi.y); y++)
        for (int x = int(lo.x); x <= int(hi.x); x++) {
            Rgb p = Pixel(shaded, x, y), n = Pixel(normals, x, y);
            if (IsDisk(p) || IsDisk(n)) continue;
            double b = Brightness(p);
            if (n.r > 160) s.facingRight += b, nr++;
            if (n.r < 96) s.facingLeft += b, nl++;
            if (x < mid.x) s.leftHalf += b, nlh++;
            if (x > mid.x) s.rightHalf += b, nrh++;
        }
    s.facingRight /= std::max(1, nr), s.facingLeft /= std::max(1, nl);
    s.leftHalf /= std::max(1, nlh), s.rightHalf /= std::max(1, nrh);
    EXPECT_GT(nr, 500);
    EXPECT_GT(nl, 500);
    return s;
}

PROBE_TEST("bump-quad", BumpQuadDraggedLightLightsTheOtherSlopes) {
    std::string drag = DragScript(LightPixel(kLight), LightPixel(kLightLeft));
    Image before = Render("bump-quad", "", kSize, kSize, 1),
          after = Render("bump-quad", "", kSize, kSize, 1, drag);
    Image normals = Render("bump-quad", "normals", kSize, kSize, 1);
    ASSERT_FALSE(before.Empty());
    ASSERT_FALSE(after.Empty());
    ASSERT_FALSE(normals.Empty());
    // the disk followed the cursor
    vec2 target = LightPixel(kLightLeft);
    EXPECT_TRUE(IsDisk(Pixel(after, int(target.x), int(target.y))));
    vec2 start = LightPixel(kLight);
    EXPECT_FALSE(IsDisk(Pixel(after, int(start.x), int(start.y))));
    Sides b = Measure(before, normals), a = Measure(after, normals);
    EXPECT_GT(b.facingRight, b.facingLeft + 30)
        << "with the light at right, right-facing slopes are brighter";
    EXPECT_GT(a.facingLeft, a.facingRight + 30) << "with the light at left, left-facing slopes are brighter";
    EXPECT_GT(b.rightHalf, b.leftHalf);
    EXPECT_GT(a.leftHalf, a.rightHalf);
    EXPECT_GT(a.leftHalf, b.leftHalf) << "the side toward the moved light should brighten";
}

PROBE_TEST("bump-quad", BumpQuadDeeperBumpsShadeMore) {
    vec2 c = QuadPixel(.37f, .6f);
    Image normal = Render("bump-quad", "", kSize, kSize, 1);
    Image shallow =
        Render("bump-quad", "", kSize, kSize, 1, "0.1 key D shift; 0.2 key D shift; 0.3 key D shift");
    EXPECT_LT(LocalSd(shallow, c, 25), LocalSd(normal, c, 25));
}

}  // namespace
}  // namespace abinitio::test

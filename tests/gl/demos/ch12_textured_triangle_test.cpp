// Probes of textured-triangle (secs 12.2 and 12.4): texels land where the uvs say — at points across
// the triangle the pixel is the texel of the UV test image (and of the photo) at the interpolated uv,
// for the book's uvs and for the variants' changed uvs and shape, and not at a wrong mapping's texel.
//
// Probes of textured-triangle's bump variant (exercise 14.5): texture and bump map together on the
// textured triangle of 12.4 — the bump map changes the shading where the depth map (the Earth's
// elevation) has relief and not where it is flat (the oceans), and the paired texture shows through
// (blue oceans, where the depth map is 0).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Camera.h"
#include "kit/TexturedTriangleScene.h"
#include "probes/Texels.h"

namespace abinitio::test {
namespace {

using namespace probes;

constexpr int kSize = 400;

// The demo's triangles and uvs and its initial view (kit/TexturedTriangleScene.h).
using namespace kit::textured_triangle_scene;

mat4 TriangleView() { return StartCamera(kSize, kSize).fullview; }

// Compares the image with texture t mapped by uvs onto the triangle pts, at barycentric grid points.
Matches CompareTriangle(const Image &image, const Image &t, const vec3 *pts, const vec2 *uvs) {
    Matches m;
    mat4 view = TriangleView();
    const int n = 40;
    for (int i = 1; i < n; i++)
        for (int j = 1; i + j < n; j++) {
            float b1 = float(i) / n, b2 = float(j) / n, b0 = 1 - b1 - b2;
            vec3 p = pts[0] * b0 + pts[1] * b1 + pts[2] * b2;
            vec2 uv = uvs[0] * b0 + uvs[1] * b1 + uvs[2] * b2;
            vec2 s = ScreenPoint(p, view, kSize, kSize);
            Rgb texel;
            if (!Inside(image, s) || !UniformTexel(t, uv, 6, texel)) continue;
            m.checked++;
            m.matched += Distance(Pixel(image, int(s.x), int(s.y)), texel) <= 24;
        }
    return m;
}

PROBE_TEST("textured-triangle", TriangleUvTestTexelsLandWhereUvsSay) {
    const Image &uvTest = Asset("uvtest.png");
    ASSERT_FALSE(uvTest.Empty());
    struct Case {
        const char *variant;
        const vec3 *pts;
        const vec2 *uvs, *wrongUvs;
    } cases[] = {{"", kBookPoints, kBookUvs, kChangedUvs},
                 {"changed-uvs", kBookPoints, kChangedUvs, kBookUvs},
                 {"changed-shape", kMovedPoints, kBookUvs, kChangedUvs}};
    for (const Case &c : cases) {
        Image image = Render("textured-triangle", c.variant, kSize, kSize, .2, "0.1 key T");
        ASSERT_FALSE(image.Empty());
        Matches right = CompareTriangle(image, uvTest, c.pts, c.uvs);
        Matches wrong = CompareTriangle(image, uvTest, c.pts, c.wrongUvs);
        Matches wrongShape =
            CompareTriangle(image, uvTest, c.pts == kBookPoints ? kMovedPoints : kBookPoints, c.uvs);
        std::printf("%s: %d of %d match; wrong uvs %d of %d; wrong shape %d of %d\n", c.variant,
                    right.matched, right.checked, wrong.matched, wrong.checked, wrongShape.matched,
                    wrongShape.checked);
        EXPECT_GT(right.checked, 200) << c.variant;
        EXPECT_GT(right.Fraction(), .97) << c.variant << ": texels are not where the uvs say";
        EXPECT_LT(wrong.Fraction(), .7) << c.variant << ": the probe cannot tell these uvs apart";
        EXPECT_LT(wrongShape.Fraction(), .8) << c.variant << ": the probe cannot tell the shapes apart";
    }
}

// The photo too: the mean colour error over the triangle against the photo at the uvs is small (the
// mipmapped image is a little blurred), and much larger against the photo upside down.
PROBE_TEST("textured-triangle", TrianglePhotoFollowsUvs) {
    const Image &photo = Asset("chelsea.png");
    ASSERT_FALSE(photo.Empty());
    Image image = Render("textured-triangle", "", kSize, kSize);
    ASSERT_FALSE(image.Empty());
    mat4 view = TriangleView();
    double right = 0, flipped = 0;
    int count = 0;
    const int n = 30;
    for (int i = 1; i < n; i++)
        for (int j = 1; i + j < n; j++) {
            float b1 = float(i) / n, b2 = float(j) / n, b0 = 1 - b1 - b2;
            vec3 p = kBookPoints[0] * b0 + kBookPoints[1] * b1 + kBookPoints[2] * b2;
            vec2 uv = kBookUvs[0] * b0 + kBookUvs[1] * b1 + kBookUvs[2] * b2;
            vec2 s = ScreenPoint(p, view, kSize, kSize);
            Rgb pixel = Pixel(image, int(s.x), int(s.y));
            int x = int(uv.x * (photo.width - 1)), y = int(uv.y * (photo.height - 1));
            right += Distance(pixel, Texel(photo, x, y)) / 3.;
            flipped += Distance(pixel, Texel(photo, x, photo.height - 1 - y)) / 3.;
            count++;
        }
    right /= count, flipped /= count;
    std::printf("photo: mean error %.1f at the uvs, %.1f upside down\n", right, flipped);
    EXPECT_LT(right, 12);
    EXPECT_GT(flipped, 2 * right + 10);
}

}  // namespace
}  // namespace abinitio::test

// Probes of textured-triangle's bump variant (exercise 14.5): texture and bump map together on the
// textured triangle of 12.4 — the bump map changes the shading where the depth map (the Earth's
// elevation) has relief and not where it is flat (the oceans), and the paired texture shows through
// (blue oceans, where the depth map is 0).
namespace abinitio::test::bump {
namespace {

constexpr int kSize = 400;
// The demo's triangle, uvs and view (kit/TexturedTriangleScene.h).
using namespace kit::textured_triangle_scene;

// The largest height step (0..255) between neighbours within r texels of uv in the depth map.
int Relief(const Image &depth, vec2 uv, int r) {
    int cx = int(uv.x * depth.width), cy = int(uv.y * depth.height), most = 0;
    auto h = [&](int x, int y) {
        return int(depth.At(std::clamp(x, 0, depth.width - 1), std::clamp(y, 0, depth.height - 1))[0]);
    };
    for (int y = cy - r; y <= cy + r; y++)
        for (int x = cx - r; x <= cx + r; x++)
            most = std::max({most, std::abs(h(x + 1, y) - h(x, y)), std::abs(h(x, y + 1) - h(x, y))});
    return most;
}

PROBE_TEST("textured-triangle", BumpVariantShadesTheDepthMapsRelief) {
    Image depth;
    std::string error;
    ASSERT_TRUE(
        ReadImage(std::string(ABINITIO_SOURCE_DIR) + "/assets/textures/earth/srtm_ramp2.world.5400x2700.jpg",
                  depth, &error))
        << error;
    Image bumped = Render("textured-triangle", "bump", kSize, kSize, .3),
          unbumped = Render("textured-triangle", "bump", kSize, kSize, .3, "0.1 key N");
    ASSERT_FALSE(bumped.Empty() || unbumped.Empty());
    Camera camera = StartCamera(kSize, kSize);
    vec2 s[3];
    for (int k = 0; k < 3; k++) s[k] = ScreenPoint(kBookPoints[k], camera.fullview, kSize, kSize);
    auto edge = [](vec2 p, vec2 q, vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    float area = edge(s[0], s[1], s[2]);
    double reliefDiff = 0, flatDiff = 0;
    int nRelief = 0, nFlat = 0, blueFlat = 0;
    for (int y = 0; y < kSize; y++)
        for (int x = 0; x < kSize; x++) {
            vec2 q(x + .5f, y + .5f);
            // barycentric weights (the triangle faces the eye head on, so they are the object's)
            float w0 = edge(s[1], s[2], q) / area, w1 = edge(s[2], s[0], q) / area, w2 = 1 - w0 - w1;
            if (std::min({w0, w1, w2}) < .02f) continue;
            vec2 uv = w0 * kBookUvs[0] + w1 * kBookUvs[1] + w2 * kBookUvs[2];
            int relief = Relief(depth, uv, 2), d = Distance(Pixel(bumped, x, y), Pixel(unbumped, x, y));
            if (relief >= 12) reliefDiff += d, nRelief++;
            if (relief <= 1) {
                flatDiff += d, nFlat++;
                Rgb c = Pixel(bumped, x, y);
                blueFlat += c.b > c.r + 10;
            }
        }
    reliefDiff /= std::max(nRelief, 1), flatDiff /= std::max(nFlat, 1);
    std::printf("bump triangle: %d relief pixels differ by %.1f, %d flat ones by %.1f (%d blue)\n", nRelief,
                reliefDiff, nFlat, flatDiff, blueFlat);
    EXPECT_GT(nRelief, 500);
    EXPECT_GT(nFlat, 5000);
    EXPECT_GT(reliefDiff, 15) << "the bump map does not show the depth map's relief";
    EXPECT_LT(flatDiff, 3) << "the shading changed where the depth map is flat";
    EXPECT_GT(blueFlat, nFlat * 8 / 10) << "the Earth's texture (blue oceans) does not show";
}

}  // namespace
}  // namespace abinitio::test::bump

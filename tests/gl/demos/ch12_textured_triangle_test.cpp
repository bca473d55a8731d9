// Probes of textured-triangle (secs 12.2 and 12.4): texels land where the uvs say — at points across
// the triangle the pixel is the texel of the UV test image (and of the photo) at the interpolated uv,
// for the book's uvs and for the variants' changed uvs and shape, and not at a wrong mapping's texel.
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

// The demo's triangles and uvs (TexturedTriangle in ch12_textured_triangle.cpp) and its initial view.
const vec3 bookPoints[] = {{-.4f, -.5f, 0}, {-.1f, .8f, 0}, {.6f, -.5f, 0}};
const vec3 movedPoints[] = {{-.4f, -.5f, 0}, {.5f, .8f, 0}, {.6f, -.5f, 0}};
const vec2 bookUvs[] = {{0, 0}, {0, 1}, {1, 1}};
const vec2 changedUvs[] = {{0, 1}, {1, 1}, {1, 0}};

mat4 TriangleView() { return Camera(kSize, kSize, vec3(0, 0, 0), vec3(-.1f, -.15f, -3), 30).fullview; }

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
    } cases[] = {{"", bookPoints, bookUvs, changedUvs},
                 {"changed-uvs", bookPoints, changedUvs, bookUvs},
                 {"changed-shape", movedPoints, bookUvs, changedUvs}};
    for (const Case &c : cases) {
        Image image = Render("textured-triangle", c.variant, kSize, kSize, .2, "0.1 key T");
        ASSERT_FALSE(image.Empty());
        Matches right = CompareTriangle(image, uvTest, c.pts, c.uvs);
        Matches wrong = CompareTriangle(image, uvTest, c.pts, c.wrongUvs);
        Matches wrongShape =
            CompareTriangle(image, uvTest, c.pts == bookPoints ? movedPoints : bookPoints, c.uvs);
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
            vec3 p = bookPoints[0] * b0 + bookPoints[1] * b1 + bookPoints[2] * b2;
            vec2 uv = bookUvs[0] * b0 + bookUvs[1] * b1 + bookUvs[2] * b2;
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

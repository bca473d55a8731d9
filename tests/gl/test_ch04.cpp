// Probes of chapter 4's pictures: the colourful triangle's corners are red, green and blue with a
// mix inside and white outside; the letter is covered without seams and every pixel has the
// colour interpolation predicts; interleaved attributes draw the same picture; the alternate
// variant shades every other triangle flat.
#include <algorithm>
#include <cmath>

#include "kit/Letter.h"
#include "Harness.h"

namespace abinitio::test {
using namespace abinitio::kit;
namespace {

// Window position (pixels, y up) of a clip-space point.
vec2 ToPixels(vec2 ndc, int w, int h) { return {(ndc.x + 1) / 2 * w, (ndc.y + 1) / 2 * h}; }

// The pixel whose area holds the window position p.
Rgb PixelAt(const Image &image, vec2 p) { return Pixel(image, int(p.x), int(p.y)); }

// 0..255 form of a 0..1 colour.
Rgb ToRgb(vec3 c) {
    return {int(std::lround(255 * c.x)), int(std::lround(255 * c.y)), int(std::lround(255 * c.z))};
}

float SegmentDistance(vec2 p, vec2 a, vec2 b) {
    vec2 ab = b - a;
    float t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.f, 1.f);
    return length(p - (a + t * ab));
}

// The letter's corners in window pixels, as the letter demo places them (SetUnitSize to .9).
std::vector<vec2> LetterPixels(int w, int h) {
    std::vector<vec2> p = letter::UnitPoints(.9f);
    for (vec2 &q : p) q = ToPixels(q, w, h);
    return p;
}

// Pixels farther than margin from the letter's outline that differ (by more than tolerance) from
// what the letter predicts: the interpolated vertex colours inside, the background outside.
int LetterMismatches(const Image &image, const std::vector<vec2> &pts, Rgb background, int *checked = nullptr,
                     float margin = 1.5f, int tolerance = 12) {
    std::vector<int2> outline = letter::OutlineEdges();
    int wrong = 0, n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            vec2 c(x + .5f, y + .5f);
            float d = 1e9f;
            for (int2 e : outline) d = std::min(d, SegmentDistance(c, pts[e.i1], pts[e.i2]));
            if (d < margin) continue;
            vec3 color;
            Rgb expect = letter::ColorAt(pts, c, &color) ? ToRgb(color) : background;
            n++;
            wrong += Distance(Pixel(image, x, y), expect) > tolerance;
        }
    if (checked) *checked = n;
    return wrong;
}

// Triangle corners (clip space) and colours as the book gives them (sec 4.3).
const vec2 corners[] = {{-.45f, -.45f}, {.1f, .45f}, {.75f, 0}};
const vec3 cornerColors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

PROBE_TEST("triangle", TriangleCornersAreRGBWithMixInside) {
    Image image = Render("triangle", "", 256, 256);
    ASSERT_FALSE(image.Empty());
    vec2 centroid = (corners[0] + corners[1] + corners[2]) / 3;
    for (int i = 0; i < 3; i++) {
        // A tenth of the way from a corner to the centroid: 90% that corner's colour, 10% the
        // centroid's even mix, as interpolation predicts.
        vec2 p = lerp(corners[i], centroid, .1f);
        vec3 expect = .9f * cornerColors[i] + .1f * vec3(1.f / 3);
        Rgb e = ToRgb(expect), got = PixelAt(image, ToPixels(p, 256, 256));
        EXPECT_TRUE(Near(got, e.r, e.g, e.b, 12))
            << "corner " << i << ": " << got.r << "," << got.g << "," << got.b;
        // Beyond the corner, away from the centroid: white background.
        vec2 out = ToPixels(corners[i], 256, 256) + 8 * normalize(corners[i] - centroid);
        EXPECT_TRUE(Near(PixelAt(image, out), 255, 255, 255, 0)) << "outside corner " << i;
    }
    Rgb mid = PixelAt(image, ToPixels(centroid, 256, 256));
    EXPECT_TRUE(Near(mid, 85, 85, 85, 12)) << "centroid " << mid.r << "," << mid.g << "," << mid.b;
    // Beyond each edge (the edge's midpoint pushed away from the centroid) is white too.
    for (int i = 0; i < 3; i++) {
        vec2 m = (corners[i] + corners[(i + 1) % 3]) / 2;
        vec2 out = ToPixels(m, 256, 256) + 6 * normalize(m - centroid);
        EXPECT_TRUE(Near(PixelAt(image, out), 255, 255, 255, 0)) << "outside edge " << i;
    }
    for (vec2 p : {vec2(3, 3), vec2(250, 250), vec2(3, 250), vec2(250, 3)})
        EXPECT_TRUE(Near(PixelAt(image, p), 255, 255, 255, 0));
}

TEST(Probe, LetterDesignHasNoCrossingVertices) {
    // A vertex lying inside another triangle's edge (figure 4-5, middle) would make a seam.
    std::vector<int3> tris(letter::triangles, letter::triangles + letter::nTriangles);
    EXPECT_TRUE(ConsistentlyOriented(tris));
    for (const int3 &t : letter::triangles) {
        EXPECT_GT(
            cross(letter::points[t.i2] - letter::points[t.i1], letter::points[t.i3] - letter::points[t.i1]),
            0)
            << "a triangle is clockwise";
        int ids[] = {t.i1, t.i2, t.i3};
        for (int k = 0; k < 3; k++)
            for (int v = 0; v < letter::nPoints; v++) {
                vec2 a = letter::points[ids[k]], b = letter::points[ids[(k + 1) % 3]];
                if (v == ids[k] || v == ids[(k + 1) % 3]) continue;
                EXPECT_GT(SegmentDistance(letter::points[v], a, b), 1e-4f) << "vertex " << v << " on an edge";
            }
    }
}

PROBE_TEST("letter", LetterHasNoSeamsAndInterpolatedColors) {
    Image image = Render("letter", "", 256, 256);
    ASSERT_FALSE(image.Empty());
    int checked = 0, wrong = LetterMismatches(image, LetterPixels(256, 256), {255, 255, 255}, &checked);
    EXPECT_GT(checked, 256 * 256 / 2);
    EXPECT_EQ(wrong, 0) << "pixels off the letter's predicted colours (a seam shows white)";
    // The letter fills a good part of the window, and its top-right corner is blue (vertex 8).
    std::vector<vec2> pts = LetterPixels(256, 256);
    vec2 tip = lerp(pts[8], (pts[6] + pts[7] + pts[9]) / 3, .1f);
    Rgb p = PixelAt(image, tip);
    EXPECT_GT(p.b, 200);
    EXPECT_LT(p.r + p.g, 120);
}

TEST(Probe, LetterIsTheSameShapeWhenWindowIsWide) {
    // The letter is in clip space, so it stretches with the window but stays seamless.
    Image image = Render("letter", "", 320, 200);
    ASSERT_FALSE(image.Empty());
    EXPECT_EQ(LetterMismatches(image, LetterPixels(320, 200), {255, 255, 255}), 0);
}

TEST(Probe, LetterInterleavedDrawsTheSamePicture) {
    Image contiguous = Render("letter", "", 256, 256),
          interleaved = Render("letter", "interleaved", 256, 256);
    ASSERT_FALSE(interleaved.Empty());
    EXPECT_EQ(MeanDifference(contiguous, interleaved), 0);
}

TEST(Probe, LetterAlternateShadesEveryOtherTriangleFlat) {
    Image alternate = Render("letter", "alternate", 256, 256), colorful = Render("letter", "", 256, 256);
    ASSERT_FALSE(alternate.Empty());
    std::vector<vec2> pts = LetterPixels(256, 256);
    for (int i = 0; i < letter::nTriangles; i++) {
        const int3 &t = letter::triangles[i];
        vec2 a = pts[t.i1], b = pts[t.i2], c = pts[t.i3];
        int n = 0, notFlat = 0, differsFromColorful = 0, colorfulSpread = 0;
        Rgb first{};
        for (int y = 0; y < 256; y++)
            for (int x = 0; x < 256; x++) {
                vec2 p(x + .5f, y + .5f);
                // Pixels at least 2 from the triangle's edges and inside it.
                float d =
                    std::min({SegmentDistance(p, a, b), SegmentDistance(p, b, c), SegmentDistance(p, c, a)});
                float area = cross(b - a, c - a);
                bool inside = cross(b - a, p - a) / area >= 0 && cross(c - b, p - b) / area >= 0 &&
                              cross(a - c, p - c) / area >= 0;
                if (!inside || d < 2) continue;
                Rgb q = Pixel(alternate, x, y), r = Pixel(colorful, x, y);
                if (n++ == 0) first = q;
                notFlat += Distance(q, first) > 3;
                differsFromColorful += Distance(q, r) > 3;
                colorfulSpread = std::max(colorfulSpread, Distance(r, Pixel(colorful, int(a.x), int(a.y))));
            }
        ASSERT_GT(n, 10) << "triangle " << i << " too small to probe";
        if (i % 2 == 0) {
            EXPECT_EQ(notFlat, 0) << "even triangle " << i << " is not one flat colour";
            EXPECT_GT(differsFromColorful, n / 2) << "even triangle " << i << " looks like the colourful one";
        } else {
            EXPECT_EQ(differsFromColorful, 0) << "odd triangle " << i << " is not colourful";
            EXPECT_GT(notFlat, n / 4) << "odd triangle " << i << " is flat";
        }
        EXPECT_GT(colorfulSpread, 60) << "the default letter's triangle " << i << " should vary";
    }
}

}  // namespace
}  // namespace abinitio::test

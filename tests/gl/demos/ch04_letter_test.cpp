// Probes of letter (secs 4.4-4.5, figure 4-4): the letter is covered without seams and every pixel
// has the colour interpolation predicts; interleaved attributes draw the same picture; the
// alternate variant shades every other triangle flat.
#include <algorithm>
#include <cmath>

#include "Harness.h"
#include "kit/LetterScenes.h"
#include "probes/Letter.h"

namespace abinitio::test {
using namespace abinitio::kit;
namespace {

using namespace probes;

// The letter's corners in window pixels, as the letter demo places them (kit/LetterScenes.h).
std::vector<vec2> LetterPixels(int w, int h) {
    return PlacedLetter(letter_scenes::kLetterUnitSize, mat4(), w, h);
}

// Pixels farther than 1.5 from the letter's outline that differ from what the letter predicts: the
// interpolated vertex colours inside, the white background outside.
LetterCheck CompareLetter(const Image &image) {
    return CompareLetters(image, {LetterPixels(image.width, image.height)}, {255, 255, 255});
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
    LetterCheck check = CompareLetter(image);
    EXPECT_GT(check.checked, 256 * 256 / 2);
    EXPECT_EQ(check.wrong, 0) << "pixels off the letter's predicted colours (a seam shows white)";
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
    EXPECT_EQ(CompareLetter(image).wrong, 0);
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
                if (!InTriangle(p, a, b, c) || d < 2) continue;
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

// Probes of chapter 13's super-sampling (demos/ch13_supersample.cpp): the letter's edge pixels take
// values between letter and background only in the multisampled half (and not when 1 sub-pixel is
// asked for; 8 is clamped, not a GL error); dragging a magnifier's source window moves both views.
#include <string>
#include <vector>

#include "AntialiasProbes.h"

namespace abinitio::test {
namespace {

using namespace antialias;

// Rows (of the letter region) of the half starting at x0 whose first non-background pixel from the
// left is a blend: far from both the background and the next pixel in (the letter's own colour,
// which changes by only a few levels a pixel). rows gets the number of rows that met the letter.
int BlendedEdgeRows(const Image &image, int x0, int *rows) {
    int blended = 0;
    *rows = 0;
    for (int y = kBottom; y < kTop; y++)
        for (int x = x0 + 1; x < x0 + kHalf - 2; x++) {
            Rgb p = Pixel(image, x, y);
            if (Distance(p, kBackground) <= 6) continue;
            (*rows)++;
            if (Distance(p, Pixel(image, x + 1, y)) > 40) blended++;
            break;
        }
    return blended;
}

PROBE_TEST("supersample", SupersampleEdgesBlendOnlyWhenMultisampled) {
    Image image = Render("supersample", "", kSize, kSize, 1, NoMagnifiers());
    ASSERT_FALSE(image.Empty());
    int rowsLeft = 0, rowsRight = 0;
    int left = BlendedEdgeRows(image, 0, &rowsLeft), right = BlendedEdgeRows(image, kHalf, &rowsRight);
    ASSERT_GT(rowsLeft, 100) << "no letter in the left half";
    ASSERT_GT(rowsRight, 100) << "no letter in the right half";
    EXPECT_LE(left, 3) << "the single-sampled letter has blended edge pixels";
    EXPECT_GT(right, rowsRight / 2) << "the multisampled letter's edge pixels are not blended";
    // the same letter in both halves: the same rows meet it
    EXPECT_NEAR(rowsLeft, rowsRight, 3);
}

PROBE_TEST("supersample", SupersampleOneSampleIsAliasedAndEightIsClamped) {
    Image one = Render("supersample", "", kSize, kSize, 1, NoMagnifiers("; 0.1 key 1"));
    ASSERT_FALSE(one.Empty());
    EXPECT_EQ(Region(one, 0), Region(one, kHalf)) << "with 1 sub-pixel both halves should be alike";
    // 2 sub-pixels blend too (llvmpipe gives 4 when asked for 2, which GL allows: never fewer)
    Image two = Render("supersample", "", kSize, kSize, 1, NoMagnifiers("; 0.1 key 2"));
    int rows = 0;
    EXPECT_GT(BlendedEdgeRows(two, kHalf, &rows), rows / 4);
    // 8 (more than llvmpipe's GL_MAX_SAMPLES) must be clamped, not raise a GL error (Render fails
    // on GL errors), and still anti-alias
    Image eight = Render("supersample", "", kSize, kSize, 1, NoMagnifiers("; 0.1 key 8"));
    ASSERT_FALSE(eight.Empty());
    EXPECT_GT(BlendedEdgeRows(eight, kHalf, &rows), rows / 2);
}

// Mean absolute channel difference of two renders within the rectangle x1..x2, y1..y2.
double RegionDifference(const Image &a, const Image &b, int x1, int x2, int y1, int y2) {
    double sum = 0;
    int n = 0;
    for (int y = y1; y <= y2; y++)
        for (int x = x1; x <= x2; x++, n++) sum += Distance(Pixel(a, x, y), Pixel(b, x, y)) / 3.0;
    return sum / n;
}

PROBE_TEST("supersample", SupersampleMagnifiersMoveTogether) {
    Image before = Render("supersample", "", kSize, kSize, 1),
          hidden = Render("supersample", "", kSize, kSize, 1, NoMagnifiers());
    ASSERT_FALSE(before.Empty());
    ASSERT_FALSE(hidden.Empty());
    // the left source window's outline: what the magnifier adds to the left half's letter region
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = kBottom; y < kTop; y++)
        for (int x = 0; x < kHalf; x++)
            if (Distance(Pixel(before, x, y), Pixel(hidden, x, y)) > 30) sx += x, sy += y, n++;
    ASSERT_GT(n, 20) << "no magnifier source outline";
    vec2 from(float(sx / n), float(sy / n)), to = from + vec2(70, 100);  // into the letter's top bar
    std::string drag = "0.1 down " + std::to_string(from.x) + " " + std::to_string(from.y) + "; 0.2 move " +
                       std::to_string(to.x) + " " + std::to_string(to.y) + "; 0.3 up " +
                       std::to_string(to.x) + " " + std::to_string(to.y);
    Image after = Render("supersample", "", kSize, kSize, 1, drag);
    ASSERT_FALSE(after.Empty());
    // both enlarged views (below each half) now show another part of the letter
    int y2 = kBottom - 20;
    EXPECT_GT(RegionDifference(before, after, 10, kHalf - 50, 10, y2), 20) << "the left view did not move";
    EXPECT_GT(RegionDifference(before, after, kHalf + 10, kSize - 50, 10, y2), 20)
        << "the right view did not follow";
    // inside the letter both halves are alike, so the two views, a half apart, nearly agree
    double sum = 0;
    int count = 0;
    for (int y = 10; y <= y2; y++)
        for (int x = 10; x <= kHalf - 50; x++, count++)
            sum += Distance(Pixel(after, x, y), Pixel(after, x + kHalf, y)) / 3.0;
    EXPECT_LT(sum / count, 3) << "the two views show different places";
}

}  // namespace
}  // namespace abinitio::test

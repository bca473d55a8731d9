// Probes of chapter 13 (antialias): the letter's edge pixels take values between letter and
// background only in the multisampled half (and not when 1 sub-pixel is asked for; 8 is clamped, not a
// GL error); smooth lines leave partly covered pixels, aliased ones none; the mipmapped floor turns
// even grey far away where nearest filtering flickers black and white, and all three filters agree
// near the eye.
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400, kHalf = kSize / 2;
// The demo's background (kBackground in demos/ch13_antialias.cpp) and sky.
const Rgb kBackground{31, 33, 43}, kSky{115, 153, 204};
// The letter and the cube lie in each half's upper part: below the label, above the magnifiers.
constexpr int kTop = kSize - 30, kBottom = int(.45f * kSize);

// Without the magnifiers (key M), whose outlines would cross the letter's edge.
std::string NoMagnifiers(const std::string &more = "") { return "0.05 key M" + more; }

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

// The letter region of one half as pixels, to compare halves and renders.
std::vector<int> Region(const Image &image, int x0) {
    std::vector<int> v;
    for (int y = kBottom; y < kTop; y++)
        for (int x = x0; x < x0 + kHalf; x++) {
            Rgb p = Pixel(image, x, y);
            v.insert(v.end(), {p.r, p.g, p.b});
        }
    return v;
}

PROBE_TEST("antialias", AntialiasEdgesBlendOnlyWhenMultisampled) {
    Image image = Render("antialias", "", kSize, kSize, 1, NoMagnifiers());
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

PROBE_TEST("antialias", AntialiasOneSampleIsAliasedAndEightIsClamped) {
    Image one = Render("antialias", "", kSize, kSize, 1, NoMagnifiers("; 0.1 key 1"));
    ASSERT_FALSE(one.Empty());
    EXPECT_EQ(Region(one, 0), Region(one, kHalf)) << "with 1 sub-pixel both halves should be alike";
    // 2 sub-pixels blend too (llvmpipe gives 4 when asked for 2, which GL allows: never fewer)
    Image two = Render("antialias", "", kSize, kSize, 1, NoMagnifiers("; 0.1 key 2"));
    int rows = 0;
    EXPECT_GT(BlendedEdgeRows(two, kHalf, &rows), rows / 4);
    // 8 (more than llvmpipe's GL_MAX_SAMPLES) must be clamped, not raise a GL error (Render fails
    // on GL errors), and still anti-alias
    Image eight = Render("antialias", "", kSize, kSize, 1, NoMagnifiers("; 0.1 key 8"));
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

PROBE_TEST("antialias", AntialiasMagnifiersMoveTogether) {
    Image before = Render("antialias", "", kSize, kSize, 1),
          hidden = Render("antialias", "", kSize, kSize, 1, NoMagnifiers());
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
    Image after = Render("antialias", "", kSize, kSize, 1, drag);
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

// Pixels of the cube region of a half that are neither background nor full white: partly covered.
int PartialLinePixels(const Image &image, int x0, int *lit) {
    int partial = 0;
    *lit = 0;
    for (int y = kBottom; y < kTop; y++)
        for (int x = x0 + 2; x < x0 + kHalf - 2; x++) {
            Rgb p = Pixel(image, x, y);
            if (Distance(p, kBackground) <= 6) continue;
            (*lit)++;
            if (!Near(p, 255, 255, 255, 6)) partial++;
        }
    return partial;
}

PROBE_TEST("antialias", AntialiasSmoothLinesHavePartialCoverage) {
    Image image = Render("antialias", "lines", kSize, kSize, 1, NoMagnifiers());
    ASSERT_FALSE(image.Empty());
    int litLeft = 0, litRight = 0;
    int left = PartialLinePixels(image, 0, &litLeft), right = PartialLinePixels(image, kHalf, &litRight);
    EXPECT_GT(litLeft, 500) << "no aliased lines";
    EXPECT_EQ(left, 0) << "aliased lines have partly covered pixels";
    EXPECT_GT(right, litRight / 2) << "smooth lines are not coverage-blended";
    // S: super-sampled lines instead, blended too
    Image msaa = Render("antialias", "lines", kSize, kSize, 1, NoMagnifiers("; 0.1 key S"));
    int lit = 0;
    EXPECT_GT(PartialLinePixels(msaa, kHalf, &lit), lit / 3);
    EXPECT_NE(Region(msaa, kHalf), Region(image, kHalf));
}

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

PROBE_TEST("antialias", AntialiasMipmapFarAwayIsEvenGrey) {
    const int w = 600, h = 400, panel = w / 3;
    Image image = Render("antialias", "mipmap", w, h, 1);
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

PROBE_TEST("antialias", AntialiasMipmapKeyShowsOneFilter) {
    // F once: nearest across the whole window, so the right third flickers too
    Image image = Render("antialias", "mipmap", 600, 400, 1, "0.1 key F");
    ASSERT_FALSE(image.Empty());
    int top = FloorTop(image, 500);
    double mean, sd;
    Stats(image, 406, 594, top - 20, top - 4, mean, sd);
    EXPECT_GT(sd, 60);
}

}  // namespace
}  // namespace abinitio::test

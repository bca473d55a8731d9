// Probes of chapter 17's text demo: pixel-positioned lines inside the boxes their fonts' widths and
// ascenders give; cube corner labels at the ScreenPoint of their anchors as the cube turns; spiral
// text all round the centre; text on the Bézier curve near the curve and, with the upright frame, on
// one side of it through the inflection (while the book's Frenet frame flips it, figure 17-3 bonus).
// The six lines are six bands of ink, none touching the next, and the 16-pixel Hack line sits below
// the 40-pixel line by at least that line's descent (spacing from the fonts' metrics).
// The demo's layout, view and curve are kit/TextScene.h's.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Harness.h"
#include "abinitio/Bezier.h"
#include "abinitio/Camera.h"
#include "abinitio/Headless.h"
#include "abinitio/Text.h"
#include "kit/TextScene.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;
using namespace kit::text_scene;
const Camera kCamera = StartCamera(kSize, kSize);

// The demo's dark blue ink (anti-aliased edges included), and its red labels.
bool IsInk(Rgb p) { return p.b > p.r + 25 && p.r < 170; }
bool IsRed(Rgb p) { return p.r > p.g + 50 && p.r > p.b + 50; }

std::vector<vec2> Pixels(const Image &image, bool (*test)(Rgb)) {
    std::vector<vec2> found;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            if (test(Pixel(image, x, y))) found.push_back(vec2(float(x), float(y)));
    return found;
}

PROBE_TEST("text", LinesLieInTheirFontsBoxes) {
    Image image = Render("text", "", kSize, kSize, 0);
    ASSERT_FALSE(image.Empty());
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    std::vector<vec2> ink = Pixels(image, IsInk);
    float y = kSize - kLineTop;
    for (const TextLine &l : kLines) {
        Font font;
        ASSERT_TRUE(font.Load(l.mono ? MonospaceFontFile() : DefaultFontFile(), int(l.size), &error))
            << error;
        y -= font.LineHeight(l.size);
        float width = font.TextWidth(l.text, l.size), ascender = font.Ascender(l.size);
        // the middle of the lower-case height belongs to this line alone
        float y0 = y + .15f * ascender, y1 = y + .45f * ascender;
        int inside = 0, beyond = 0, nearEnd = 0;
        for (vec2 q : ink) {
            if (q.y < y0 || q.y > y1) continue;
            if (q.x < kLineLeft - 2 || q.x > kLineLeft + width + 2)
                beyond++;
            else
                inside++;
            if (q.x > kLineLeft + width - .35f * l.size) nearEnd++;
        }
        EXPECT_GT(inside, int(width * .2f)) << l.text << ": too little ink";
        EXPECT_EQ(beyond, 0) << l.text << ": ink outside its box";
        EXPECT_GT(nearEnd, 0) << l.text << ": the text stops short of its width";
    }
}

PROBE_TEST("text", CubeLabelsFollowTheirCorners) {
    for (double time : {0., 1.}) {
        Image image = Render("text", "", kSize, kSize, time);
        ASSERT_FALSE(image.Empty());
        mat4 model = CubeModel(time);
        for (int i = 0; i < 8; i++) {
            vec3 corner(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
            vec2 s = ScreenPoint(corner, kCamera.fullview * model, kSize, kSize);
            // the letter's body: up and right of the anchor, clear of the 7-pixel disk on it
            int red = 0;
            for (int y = int(s.y) + 4; y <= int(s.y) + 11; y++)
                for (int x = int(s.x) + 4; x <= int(s.x) + 10; x++)
                    if (x < kSize && y < kSize) red += IsRed(Pixel(image, x, y));
            EXPECT_GT(red, 3) << "no label " << char('A' + i) << " at time " << time;
        }
    }
}

PROBE_TEST("text", SpiralTextGoesAllRound) {
    Image image = Render("text", "spiral", kSize, kSize, 0);
    ASSERT_FALSE(image.Empty());
    int quadrant[4] = {0, 0, 0, 0}, nearCentre = 0;
    for (vec2 q : Pixels(image, IsInk)) {
        vec2 d = q - vec2(kSize / 2.f, kSize / 2.f);
        quadrant[(d.x > 0) + 2 * (d.y > 0)]++;
        nearCentre += length(d) < 10;
    }
    for (int n : quadrant) EXPECT_GT(n, 300);
    EXPECT_LT(nearCentre, 5) << "the spiral starts away from its centre";
}

// Signed pixel distance from q to the projected curve: positive on the left of its direction.
float SignedDistance(vec2 q) {
    float best = 1e30f, side = 0;
    for (int k = 0; k < 300; k++) {
        vec2 a = ScreenPoint(kCurve.Point(k / 300.f), kCamera.fullview, kSize, kSize);
        vec2 b = ScreenPoint(kCurve.Point((k + 1) / 300.f), kCamera.fullview, kSize, kSize);
        vec2 ab = b - a;
        float t = std::clamp(dot(q - a, ab) / dot(ab, ab), 0.f, 1.f);
        float d = length(q - (a + t * ab));
        if (d < best) best = d, side = cross(ab, q - a) >= 0 ? 1.f : -1.f;
    }
    return side * best;
}

PROBE_TEST("text", CurveTextHugsTheCurveWithoutFlipping) {
    for (std::string variant : {"curve", "curve-frenet"}) {
        Image image = Render("text", variant, kSize, kSize, 0);
        ASSERT_FALSE(image.Empty());
        std::vector<vec2> ink = Pixels(image, IsInk);
        ASSERT_GT(ink.size(), 500u) << variant;
        int far = 0, left = 0, right = 0, firstHalfRight = 0, secondHalfRight = 0;
        for (vec2 q : ink) {
            float d = SignedDistance(q);
            if (std::fabs(d) > 30) far++;
            if (std::fabs(d) < 4) continue;  // on the curve line itself
            (d > 0 ? left : right)++;
            if (d < 0) (q.x < kSize / 2.f ? firstHalfRight : secondHalfRight)++;
        }
        EXPECT_EQ(far, 0) << variant << ": text far from the curve";
        if (variant == "curve") {
            EXPECT_GT(left, 20 * right) << "characters flipped to the other side of the curve";
        } else {
            // the book's frame: before the inflection the normal points below, so the text does
            EXPECT_GT(firstHalfRight, 200) << "the Frenet frame should flip the text before the inflection";
            EXPECT_GT(left, 100) << "and after it, above";
        }
    }
}

// Dark blue ink on the cream background, its faint anti-aliased rims left out (TextScale is 1 here:
// sizes are the demo's pixels).
bool IsSolidInk(Rgb p) { return p.r < 150 && p.b < 190; }

PROBE_TEST("text", TextLinesOfDifferentSizesNeverCrowd) {
    Image image = Render("text", "", kSize, kSize, 0);
    ASSERT_FALSE(image.Empty());
    // rows with ink, from the top down, left of the cube
    struct Band {
        int top, bottom;  // rows counted from the top, inclusive
    };
    std::vector<Band> bands;
    for (int row = 0; row < kSize / 2 + 20; row++) {
        bool ink = false;
        for (int x = 0; x < 180 && !ink; x++) ink = IsSolidInk(Pixel(image, x, kSize - 1 - row));
        if (!ink) continue;
        if (!bands.empty() && bands.back().bottom == row - 1)
            bands.back().bottom = row;
        else
            bands.push_back({row, row});
    }
    ASSERT_EQ(bands.size(), 6u) << "the six lines are not six separate bands of ink";
    for (size_t i = 1; i < bands.size(); i++)
        EXPECT_GE(bands[i].top - bands[i - 1].bottom, 3) << "line " << i + 1 << " crowds the one above";
    // "Sans 40" has no descenders: the blank below it is where they would go, and more
    EXPECT_GE(bands[4].top - bands[3].bottom, 10) << "the 16-pixel line crowds the 40-pixel one";
}

}  // namespace
}  // namespace abinitio::test

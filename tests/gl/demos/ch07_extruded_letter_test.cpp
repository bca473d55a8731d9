// Probes of extruded-letter (bonus 2 of exercise 7.6): the letter has depth (its sides show) and
// turns with a drag to show its back, mirrored.
#include <algorithm>

#include "kit/ExtrudedLetterScene.h"
#include "probes/Cube.h"

namespace abinitio::test {
namespace {

using namespace probes;

// extruded-letter starts turned by kStartRotation (-35, 20 degrees); this drag undoes it.
using kit::extruded_letter_scene::kRotSpeed, kit::extruded_letter_scene::kStartRotation;
const std::string kLetterHeadOn =
    Drag(100, 100, -kStartRotation.x / kRotSpeed, kStartRotation.y / kRotSpeed, .5);

// The letter's ivory side walls: bright, low in saturation, a little warm.
bool IsWall(Rgb p) { return p.r > 120 && p.r >= p.g && p.g >= p.b && p.r - p.b < 60 && p.r - p.b > 8; }

int CountWalls(const Image &image) {
    int n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) n += IsWall(Pixel(image, x, y));
    return n;
}

PROBE_TEST("extruded-letter", ExtrudedLetterShowsItsSides) {
    Image turned = Render("extruded-letter", "", 256, 256, 1);
    Image headOn = Render("extruded-letter", "", 256, 256, 1, kLetterHeadOn);
    ASSERT_FALSE(turned.Empty());
    ASSERT_FALSE(headOn.Empty());
    Extent letter = Measure(turned, 0, 256);
    // Turned, the walls make a good part of the picture; head-on, perspective shows only the
    // inner walls (the undersides of the bars above the eye), a sliver.
    int walls = CountWalls(turned), wallsHeadOn = CountWalls(headOn);
    EXPECT_GT(walls, letter.count / 8);
    EXPECT_LT(wallsHeadOn, walls / 4);
    // The walls are shaded by their angle to the light: not all one colour.
    int darkest = 1000, brightest = 0;
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++)
            if (Rgb p = Pixel(turned, x, y); IsWall(p))
                darkest = std::min(darkest, p.r), brightest = std::max(brightest, p.r);
    EXPECT_GT(brightest - darkest, 15) << "walls at different angles should differ in shade";
}

TEST(Probe, ExtrudedLetterTurnsToShowItsBack) {
    Image front = Render("extruded-letter", "", 256, 256, 1, kLetterHeadOn);
    // Half a turn about Y (600 pixels at .3 degree each): seen from behind, the F is mirrored.
    Image back = Render("extruded-letter", "", 256, 256, 1, kLetterHeadOn + Drag(20, 100, 600, 0, .8));
    ASSERT_FALSE(front.Empty());
    ASSERT_FALSE(back.Empty());
    Extent f = Measure(front, 0, 256), b = Measure(back, 0, 256);
    // Head-on the F is 4 units wide and 5 tall.
    EXPECT_NEAR(double(f.Width()) / f.Height(), .8, .05);
    Rgb bg = Background(front);
    // Front: the top bar reaches right, the foot (1 unit wide) stays left.
    EXPECT_TRUE(IsShape(Pixel(front, f.x1 - 3, f.y1 - 3), bg));
    EXPECT_FALSE(IsShape(Pixel(front, f.x1 - 3, f.y0 + 3), bg));
    EXPECT_TRUE(IsShape(Pixel(front, f.x0 + 3, f.y0 + 3), bg));
    // Back: mirrored left to right.
    EXPECT_TRUE(IsShape(Pixel(back, b.x0 + 3, b.y1 - 3), bg));
    EXPECT_FALSE(IsShape(Pixel(back, b.x0 + 3, b.y0 + 3), bg));
    EXPECT_TRUE(IsShape(Pixel(back, b.x1 - 3, b.y0 + 3), bg));
}

}  // namespace
}  // namespace abinitio::test

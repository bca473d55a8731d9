// Probes of chapter 6's RotateLetter3D: a scripted drag changes the picture exactly as the view
// matrix Translate * RotateZ(roll) * RotateY(.3 * dx) * RotateX(-.3 * dy) predicts (mouse y up):
// half a turn's drag mirrors the letter left-right or flips it upside down, drags accumulate,
// shift-drag moves it with the cursor, and the wheel rolls it.
#include <algorithm>
#include <cmath>

#include "Harness.h"
#include "kit/LetterScenes.h"
#include "probes/Letter.h"

namespace abinitio::test {
namespace {

using namespace probes;

// Fraction of pixels (farther than 1.5 pixels from the outline) that differ from the letter
// (SetUnitSize'd as kit/LetterScenes.h says) seen through view m with no projection: colours inside, grey
// outside.
double Mismatch(const Image &image, const mat4 &m) {
    return CompareLetters(
               image,
               {PlacedLetter(kit::letter_scenes::kRotateLetter3DUnitSize, m, image.width, image.height)},
               {128, 128, 128})
        .Fraction();
}

// The image mirrored left-right (flipX) or upside down.
Image Flipped(const Image &image, bool flipX) {
    Image out(image.width, image.height);
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            int sx = flipX ? image.width - 1 - x : x, sy = flipX ? y : image.height - 1 - y;
            std::copy_n(image.At(sx, sy), 4, out.At(x, y));
        }
    return out;
}

// Centroid (pixels) of the non-grey pixels.
vec2 Centroid(const Image &image) {
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            if (!Near(Pixel(image, x, y), 128, 128, 128, 3)) sx += x + .5, sy += y + .5, n++;
    return n ? vec2(float(sx / n), float(sy / n)) : vec2(-1, -1);
}

Image Drag(const std::string &events) { return Render("rotate-letter-3d", "", 256, 256, 1, events); }

PROBE_TEST("rotate-letter-3d", RotateLetter3DHorizontalDragTurnsAboutY) {
    Image still = Drag("");
    EXPECT_LT(Mismatch(still, mat4()), .002) << "undragged letter is not upright";
    // 600 pixels at .3 deg/pixel: half a turn about Y, so the letter is seen mirrored.
    Image half = Drag("0.1 down 10 128; 0.2 move 610 128; 0.3 up 610 128");
    EXPECT_LT(Mismatch(half, RotateY(180)), .002);
    EXPECT_LT(MeanDifference(half, Flipped(still, true)), 1) << "not the left-right mirror image";
    EXPECT_GT(MeanDifference(half, still), 10);
    // 100 pixels: 30 degrees, the letter narrows by cos 30 about the vertical axis.
    EXPECT_LT(Mismatch(Drag("0.1 down 50 128; 0.2 move 150 128; 0.3 up 150 128"), RotateY(30)), .002);
}

TEST(Probe, RotateLetter3DVerticalDragTurnsAboutX) {
    Image still = Drag("");
    Image half = Drag("0.1 down 128 620; 0.2 move 128 20; 0.3 up 128 20");
    EXPECT_LT(Mismatch(half, RotateX(180)), .002);
    EXPECT_LT(MeanDifference(half, Flipped(still, false)), 1) << "not upside down";
    EXPECT_LT(Mismatch(Drag("0.1 down 128 200; 0.2 move 128 100; 0.3 up 128 100"), RotateX(30)), .002);
}

TEST(Probe, RotateLetter3DDiagonalDragHasTheBooksSigns) {
    // Right 100 and down 100: RotateY(30) * RotateX(30). A flat letter under no projection
    // shows the signs only in combination (a shear), so the wrong-sign views must not match.
    Image image = Drag("0.1 down 100 150; 0.2 move 200 50; 0.3 up 200 50");
    EXPECT_LT(Mismatch(image, RotateY(30) * RotateX(30)), .002);
    EXPECT_GT(Mismatch(image, RotateY(30) * RotateX(-30)), .05);
    EXPECT_GT(Mismatch(image, RotateY(-30) * RotateX(30)), .05);
    EXPECT_GT(Mismatch(image, RotateX(30) * RotateY(30)), .02) << "rotation order";
}

TEST(Probe, RotateLetter3DDragsAccumulate) {
    // The second drag continues from the first's rotation (rotOld), not from upright.
    Image image = Drag(
        "0.1 down 100 100; 0.2 move 200 100; 0.3 up 200 100;"
        "0.4 down 10 200; 0.5 move 10 100; 0.6 up 10 100");
    EXPECT_LT(Mismatch(image, RotateY(30) * RotateX(30)), .002);
    // Moving without the button down does nothing.
    EXPECT_LT(Mismatch(Drag("0.1 move 10 10; 0.2 move 200 200"), mat4()), .002);
}

TEST(Probe, RotateLetter3DShiftDragMovesWithTheCursor) {
    vec2 before = Centroid(Drag(""));
    Image moved = Drag("0.1 down 100 100; 0.2 move 140 70 shift; 0.3 up 140 70");
    vec2 after = Centroid(moved);
    EXPECT_NEAR(after.x - before.x, 40, .5);
    EXPECT_NEAR(after.y - before.y, -30, .5);
    EXPECT_LT(Mismatch(moved, Translate(2 * 40.f / 256, 2 * -30.f / 256, 0)), .002);
}

TEST(Probe, RotateLetter3DWheelRolls) {
    // Three notches, 10 degrees each, counter-clockwise about the window's centre.
    Image rolled = Drag("0.1 wheel 3");
    EXPECT_LT(Mismatch(rolled, RotateZ(30)), .002);
    EXPECT_GT(Mismatch(rolled, RotateZ(-30)), .05);
    // Roll comes after the drag's rotations: the letter turned about Y, then rolled.
    Image both = Drag("0.1 down 50 128; 0.2 move 150 128; 0.3 up 150 128; 0.4 wheel -2");
    EXPECT_LT(Mismatch(both, RotateZ(-20) * RotateY(30)), .002);
}

}  // namespace
}  // namespace abinitio::test

// Probes of chapter 5's rotating letter: every pixel matches the letter turned by the angle the
// elapsed time and speed imply (30 deg/s), a speed change (A, D, R, S) leaves the angle
// continuous and changes its rate, the scale variant also resizes it, and the multi variant
// turns four letters each about its own centre.
#include <algorithm>
#include <cmath>

#include "Harness.h"
#include "kit/LetterScenes.h"
#include "probes/Letter.h"

namespace abinitio::test {
namespace {

using namespace probes;

// The letter's corners in window pixels after the clip-space transform m (the demo's letter is
// SetUnitSize'd to kit/LetterScenes.h's size).
std::vector<vec2> Placed(const mat4 &m, int w, int h) {
    return PlacedLetter(kit::letter_scenes::kRotateLetterUnitSize, m, w, h);
}

// Fraction of the pixels (farther than 1.5 pixels from any outline) whose colour differs from
// the letters placed as given: interpolated vertex colours inside, grey outside.
double Mismatch(const Image &image, const std::vector<std::vector<vec2>> &letters) {
    return CompareLetters(image, letters, {128, 128, 128}).Fraction();
}

// Mismatch with the single letter turned counter-clockwise by degrees (and scaled) about the centre.
double MismatchAt(const Image &image, float degrees, float scale = 1) {
    return Mismatch(image, {Placed(RotateZ(degrees) * Scale(scale), image.width, image.height)});
}

// The image shows the letter at `degrees`, and clearly not 5 degrees either side (so the
// check could tell a wrong angle).
void ExpectAngle(const Image &image, float degrees, const char *what) {
    EXPECT_LT(MismatchAt(image, degrees), .002) << what << ": not the letter at " << degrees << " degrees";
    EXPECT_GT(MismatchAt(image, degrees - 5), .02) << what;
    EXPECT_GT(MismatchAt(image, degrees + 5), .02) << what;
}

PROBE_TEST("rotate-letter", RotateLetterTurns30DegreesPerSecond) {
    ExpectAngle(Render("rotate-letter", "", 256, 256, 0), 0, "t = 0");
    ExpectAngle(Render("rotate-letter", "", 256, 256, 1), 30, "t = 1");
    ExpectAngle(Render("rotate-letter", "", 256, 256, 2.5), 75, "t = 2.5");
    ExpectAngle(Render("rotate-letter", "", 256, 256, 8), 240, "t = 8");
}

TEST(Probe, RotateLetterSpeedChangeHasNoJump) {
    // At the moment of the key the angle is what it was (15 degrees at 0.5 s).
    Image before = Render("rotate-letter", "", 256, 256, .5);
    for (const char *key : {"A", "D", "R", "S"}) {
        Image after = Render("rotate-letter", "", 256, 256, .5, std::string("0.5 key ") + key);
        EXPECT_LT(MeanDifference(before, after), .05) << "key " << key << " made the angle jump";
    }
    // Also a frame shortly after the key is close to the frame shortly before it.
    Image just = Render("rotate-letter", "", 256, 256, 1.01, "1.0 key A");
    ExpectAngle(just, 30 + 39 * .01f, "just after A");
}

TEST(Probe, RotateLetterKeysChangeTheRate) {
    // 15 degrees by 0.5 s at 30 deg/s, then one second at the new rate.
    ExpectAngle(Render("rotate-letter", "", 256, 256, 1.5, "0.5 key A"), 15 + 39, "A: x1.3 faster");
    ExpectAngle(Render("rotate-letter", "", 256, 256, 1.5, "0.5 key D"), 15 + 21, "D: x0.7 slower");
    ExpectAngle(Render("rotate-letter", "", 256, 256, 1.5, "0.5 key R"), 15 - 30, "R: reversed");
    ExpectAngle(Render("rotate-letter", "", 256, 256, 2.5, "0.5 key R; 1.5 key R"), 15 - 30 + 30, "R twice");
}

TEST(Probe, RotateLetterResetRestores30KeepingDirection) {
    // A twice (39, then 50.7 deg/s), S at 1 s: back to 30 deg/s from the angle reached.
    float at1 = 15 + 39 * .1f + 50.7f * .4f;
    ExpectAngle(Render("rotate-letter", "", 256, 256, 2, "0.5 key A; 0.6 key A; 1.0 key S"), at1 + 30,
                "S after A");
    // Reversed and sped up, S resets the speed but keeps it reversed.
    float back = 15 - 30 * .2f - 39 * .3f;
    ExpectAngle(Render("rotate-letter", "", 256, 256, 2, "0.5 key R; 0.7 key A; 1.0 key S"), back - 30,
                "S after R");
}

TEST(Probe, RotateLetterScaleVariantShrinksAndGrows) {
    // Scale .75 + .25 cos(pi t / 2): 1 at t = 0, .75 at 1 s, .5 at 2 s, 1 again at 4 s, while
    // turning at 30 deg/s.
    EXPECT_LT(MismatchAt(Render("rotate-letter", "scale", 256, 256, 0), 0, 1), .002);
    EXPECT_LT(MismatchAt(Render("rotate-letter", "scale", 256, 256, 1), 30, .75f), .002);
    Image small = Render("rotate-letter", "scale", 256, 256, 2);
    EXPECT_LT(MismatchAt(small, 60, .5f), .002);
    EXPECT_GT(MismatchAt(small, 60, 1), .05) << "the letter did not shrink";
    EXPECT_LT(MismatchAt(Render("rotate-letter", "scale", 256, 256, 4), 120, 1), .002);
}

TEST(Probe, RotateLetterMultiTurnsEachAboutItsCentre) {
    // Half-size letters centred in the quadrants; upper-right and lower-left turn clockwise.
    auto letters = [](float degrees, int w, int h) {
        const vec2 centers[] = {{-.5f, .5f}, {.5f, .5f}, {-.5f, -.5f}, {.5f, -.5f}};
        std::vector<std::vector<vec2>> all;
        for (int i = 0; i < 4; i++) {
            float d = i == 1 || i == 2 ? -degrees : degrees;
            all.push_back(Placed(Translate(centers[i].x, centers[i].y, 0) * RotateZ(d) * Scale(.5f), w, h));
        }
        return all;
    };
    Image image = Render("rotate-letter", "multi", 256, 256, 1);
    EXPECT_LT(Mismatch(image, letters(30, 256, 256)), .002);
    EXPECT_GT(Mismatch(image, letters(-30, 256, 256)), .05);
    Image later = Render("rotate-letter", "multi", 256, 256, 4, "2 key R");
    EXPECT_LT(Mismatch(later, letters(0, 256, 256)), .002) << "60 degrees by 2 s, then back 60";
}

}  // namespace
}  // namespace abinitio::test

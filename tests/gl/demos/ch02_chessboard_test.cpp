// Probes of chessboard (sec 2.4): the squares alternate at their centres and scale with the window;
// each variant differs as the book says.
#include "Harness.h"

namespace abinitio::test {
namespace {

// The centre of square (col, row) of an 8x8 board in a w x h window.
Rgb SquareCentre(const Image &image, int col, int row) {
    return Pixel(image, int((col + 0.5) * image.width / 8), int((row + 0.5) * image.height / 8));
}

// Squares alternate black and white, the lower-left one black, at the given window size.
void ExpectChessboard(int w, int h) {
    Image image = Render("chessboard", "", w, h);
    ASSERT_FALSE(image.Empty());
    for (int row = 0; row < 8; row++)
        for (int col = 0; col < 8; col++) {
            bool black = (row % 2) == (col % 2);
            Rgb p = SquareCentre(image, col, row);
            EXPECT_TRUE(black ? Near(p, 0, 0, 0) : Near(p, 255, 255, 255))
                << w << "x" << h << " square col " << col << " row " << row;
        }
    // The squares scale with the window: a square's edge lies at w/8.
    int edge = w / 8, y = h / 16;
    EXPECT_NE(Distance(Pixel(image, edge - 2, y), Pixel(image, edge + 2, y)), 0) << "no edge at x = w/8";
}

PROBE_TEST("chessboard", SquaresAlternateAtTwoSizes) {
    ExpectChessboard(400, 400);
    ExpectChessboard(320, 200);
}

TEST(Probe, CheckerVariantIsRedAndBlackAbove) {
    Image image = Render("chessboard", "checker", 256, 256);
    ASSERT_FALSE(image.Empty());
    EXPECT_TRUE(Near(SquareCentre(image, 1, 0), 255, 255, 255));  // lower half: white squares
    EXPECT_TRUE(Near(SquareCentre(image, 0, 7), 255, 0, 0));      // upper half: red squares
    EXPECT_TRUE(Near(SquareCentre(image, 1, 7), 0, 0, 0));
}

TEST(Probe, CirclesVariantIsRadiallySymmetric) {
    Image image = Render("chessboard", "circles", 256, 256);
    ASSERT_FALSE(image.Empty());
    // Points at the same distance from the centre share a colour; the centre and one square out differ.
    for (int r : {10, 40, 70, 100})
        EXPECT_EQ(Distance(Pixel(image, 128 + r, 128), Pixel(image, 128, 128 + r)), 0) << "radius " << r;
    EXPECT_NE(Distance(Pixel(image, 128, 128), Pixel(image, 128 + 40, 128)), 0);
}

TEST(Probe, GradientVariantRisesWithXPlusY) {
    Image image = Render("chessboard", "gradient", 256, 256);
    ASSERT_FALSE(image.Empty());
    Rgb low = Pixel(image, 0, 0), mid = Pixel(image, 128, 128), high = Pixel(image, 255, 255);
    EXPECT_LT(low.r, mid.r);
    EXPECT_LT(mid.r, high.r);
    EXPECT_EQ(Distance(Pixel(image, 200, 50), Pixel(image, 50, 200)), 0) << "equal x+y, equal colour";
}

}  // namespace
}  // namespace abinitio::test

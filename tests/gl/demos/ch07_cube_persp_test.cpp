// Probes of cube-persp (sec 7.6, figures 7-11 and 7-12): a solid cube on the left, the same cube
// outlined on the right; perspective makes the far face smaller; a face seen head-on stays square at
// any window shape; F / S / the wheel / drags change the picture by the amounts the book's matrices
// predict.
#include <cmath>

#include "kit/CubePerspScene.h"
#include "probes/Cube.h"

namespace abinitio::test {
namespace {

using namespace probes;
using namespace kit::cube_persp_scene;

// The demo starts turned by kStartRotation (-30, 15 degrees); this drag (at kRotSpeed degrees per
// pixel; mouse y up turns the other way about X) undoes it: (+100, +50) pixels.
const std::string kHeadOn = Drag(100, 100, -kStartRotation.x / kRotSpeed, kStartRotation.y / kRotSpeed, .5);

// Height in pixels of the unrotated cube's near face (cube half-size kCubeSize at distance
// 1 - stretch) in a viewport h pixels tall with vertical field of view fov.
double FaceHeight(int h, double fov = kFieldOfView, double distance = -kStartTranslation.z,
                  double stretch = kCubeSize) {
    return kCubeSize / (distance - stretch) / std::tan(fov / 2 * 3.14159265 / 180) * h;
}

PROBE_TEST("cube-persp", CubePerspSolidLeftOutlinedRight) {
    // Large enough that the 5-pixel lines leave most of the outlined cube's box empty.
    Image image = Render("cube-persp", "", 1024, 512, 1);
    ASSERT_FALSE(image.Empty());
    Extent solid = Left(image), lines = Right(image);
    ASSERT_GT(solid.count, 2000) << "no cube on the left";
    ASSERT_GT(lines.count, 400) << "no lines on the right";
    // The same cube in both viewports, each centred in its half; the lines reach half their
    // width (2.5 pixels) past the silhouette on every side.
    EXPECT_NEAR(lines.Width(), solid.Width() + 5, 3);
    EXPECT_NEAR(lines.Height(), solid.Height() + 5, 3);
    EXPECT_NEAR(solid.CentreX(), 256, 12);
    EXPECT_NEAR(lines.CentreX(), 768, 12);
    // Solid: the silhouette fills most of its box. Lines: mostly background inside the box.
    EXPECT_GT(solid.Fill(), .65f);
    EXPECT_LT(lines.Fill(), .35f);
}

// Lengths of the runs of non-background pixels from (x, y) in steps of (dx, dy), n steps.
std::vector<int> Runs(const Image &image, int x, int y, int dx, int dy, int n) {
    std::vector<int> runs;
    Rgb bg = Background(image);
    int run = 0;
    for (int i = 0; i <= n; i++, x += dx, y += dy) {
        bool in = i < n && IsShape(Pixel(image, x, y), bg);
        if (in) run++;
        if (!in && run > 0) runs.push_back(run), run = 0;
    }
    return runs;
}

PROBE_TEST("cube-persp", CubePerspLinesAreFivePixelsWide) {
    // Fig. 7-11 / glLineWidth(5): head-on, the near and far faces' edges are vertical and
    // horizontal, so the middle row and column cross each edge square on; each crossing is about
    // 5 pixels. Rendered large, so that a near edge and the far edge beside it (about 9 pixels
    // apart here) are not one run.
    Image image = Render("cube-persp", "", 1024, 1024, 1, kHeadOn);
    ASSERT_FALSE(image.Empty());
    Extent lines = Right(image);
    std::vector<int> across = Runs(image, 512, int(lines.CentreY()), 1, 0, 512);
    std::vector<int> down = Runs(image, int(lines.CentreX()), 0, 0, 1, 1024);
    ASSERT_EQ(across.size(), 4u) << "the near and far faces' left and right edges";
    ASSERT_EQ(down.size(), 4u) << "the near and far faces' bottom and top edges";
    for (int run : across) EXPECT_NEAR(run, 5, 1) << "across a vertical edge";
    for (int run : down) EXPECT_NEAR(run, 5, 1) << "across a horizontal edge";
}

PROBE_TEST("cube-persp", CubePerspFarFaceIsSmaller) {
    // Head-on and stretched in z: along the middle row of the outline cross the near face's
    // vertical edges (outer pair) and the far face's (inner pair), in the ratio of their distances.
    // Rendered large enough that the 5-pixel lines of the two faces stay apart.
    Image image = Render("cube-persp", "", 1024, 512, 1, Presses("S", 5) + kHeadOn);
    ASSERT_FALSE(image.Empty());
    std::vector<float> x = Crossings(image, 256, 512, 1024);
    ASSERT_EQ(x.size(), 4u) << "expected the near and far faces' vertical edges";
    double outer = x[3] - x[0], inner = x[2] - x[1];
    double stretch = kCubeSize * std::pow(1.1, 5);
    EXPECT_GT(outer, inner + 4);
    EXPECT_NEAR(outer / inner, (1 + stretch) / (1 - stretch), .04);
    EXPECT_NEAR(outer, FaceHeight(512, kFieldOfView, -kStartTranslation.z, stretch), 2);
}

// The unrotated cube's silhouette (its near face) in the left viewport is square and as tall as the
// vertical field of view predicts, whatever the viewport's aspect ratio.
void ExpectSquareFace(int w, int h) {
    Image image = Render("cube-persp", "", w, h, 1, kHeadOn);
    ASSERT_FALSE(image.Empty());
    Extent face = Left(image);
    EXPECT_NEAR(face.Width(), face.Height(), 2) << w << "x" << h;
    EXPECT_NEAR(face.Height(), FaceHeight(h), 2) << w << "x" << h;
    EXPECT_NEAR(face.CentreX(), w / 4.0, 2) << w << "x" << h;
    EXPECT_GT(face.Fill(), .95f) << "a head-on face is a filled square";
}

PROBE_TEST("cube-persp", CubePerspHeadOnFaceStaysSquare) {
    ExpectSquareFace(512, 256);  // square viewports
    ExpectSquareFace(400, 300);  // tall viewports
    ExpectSquareFace(600, 200);  // wide viewports
}

TEST(Probe, CubePerspFovWidensAndNarrows) {
    double base = Left(Render("cube-persp", "", 512, 256, 1, kHeadOn)).Height();
    double wider = Left(Render("cube-persp", "", 512, 256, 1, Presses("F", 2) + kHeadOn)).Height();
    double narrower =
        Left(Render("cube-persp", "", 512, 256, 1, Presses("F", 2, "shift") + kHeadOn)).Height();
    // 5 degrees a press: the cube shrinks by tan(15)/tan(20) at 40 degrees and grows at 20 degrees.
    EXPECT_NEAR(wider / base, std::tan(15 * 3.14159265 / 180) / std::tan(20 * 3.14159265 / 180), .04);
    EXPECT_NEAR(narrower / base, std::tan(15 * 3.14159265 / 180) / std::tan(10 * 3.14159265 / 180), .04);
}

TEST(Probe, CubePerspFovIsClamped) {
    auto render = [](int n, const char *mods) {
        return Render("cube-persp", "", 256, 128, 1, Presses("F", n, mods));
    };
    // 24 presses from 30 degrees reach 150; more change nothing. 5 shift presses reach 5.
    EXPECT_EQ(MeanDifference(render(24, ""), render(30, "")), 0);
    EXPECT_GT(MeanDifference(render(23, ""), render(24, "")), 0);
    EXPECT_EQ(MeanDifference(render(5, "shift"), render(9, "shift")), 0);
    EXPECT_GT(MeanDifference(render(4, "shift"), render(5, "shift")), 0);
}

TEST(Probe, CubePerspStretchLengthensZ) {
    // Turned 90 degrees about Y, the cube's z axis runs across the screen: S widens the
    // silhouette by 1.1 a press and leaves its height alone; shift-S narrows it by 0.9.
    std::string side = Drag(100, 100, 400, 50, .5);
    Extent plain = Left(Render("cube-persp", "", 512, 256, 1, side));
    Extent stretched = Left(Render("cube-persp", "", 512, 256, 1, Presses("S", 5) + side));
    Extent squashed = Left(Render("cube-persp", "", 512, 256, 1, Presses("S", 3, "shift") + side));
    EXPECT_NEAR(plain.Width(), plain.Height(), 2);
    EXPECT_NEAR(stretched.Height(), plain.Height(), 2);
    EXPECT_NEAR(squashed.Height(), plain.Height(), 2);
    EXPECT_NEAR(double(stretched.Width()) / plain.Width(), std::pow(1.1, 5), .05);
    EXPECT_NEAR(double(squashed.Width()) / plain.Width(), std::pow(.9, 3), .05);
}

PROBE_TEST("cube-persp", CubePerspWheelDolliesTheBooksWay) {
    double base = Left(Render("cube-persp", "", 512, 256, 1, kHeadOn)).Height();
    // Each wheel step moves the cube .1 along z the book's way (tranNew.z += spin > 0 ? -.1f : .1f):
    // forward farther (to z = -1.2), back nearer (-.8).
    double farther =
        Left(Render("cube-persp", "", 512, 256, 1, "0.1 wheel 1; 0.2 wheel 1; " + kHeadOn)).Height();
    double nearer =
        Left(Render("cube-persp", "", 512, 256, 1, "0.1 wheel -1; 0.2 wheel -1; " + kHeadOn)).Height();
    EXPECT_NEAR(nearer / base, FaceHeight(256, kFieldOfView, .8) / FaceHeight(256), .04);
    EXPECT_NEAR(farther / base, FaceHeight(256, kFieldOfView, 1.2) / FaceHeight(256), .04);
}

// Colour near each corner of the left viewport's cube silhouette, 4 pixels in:
// lower left, lower right, upper right, upper left.
std::vector<Rgb> CornerColours(const Image &image) {
    Extent e = Left(image);
    return {Pixel(image, e.x0 + 4, e.y0 + 4), Pixel(image, e.x1 - 4, e.y0 + 4),
            Pixel(image, e.x1 - 4, e.y1 - 4), Pixel(image, e.x0 + 4, e.y1 - 4)};
}

// The corner colours are the expected cube corners' colours (blended a little with their neighbours).
void ExpectCorners(const Image &image, const std::vector<Rgb> &expected, const char *what) {
    std::vector<Rgb> got = CornerColours(image);
    for (int i = 0; i < 4; i++)
        EXPECT_TRUE(Near(got[i], expected[i].r, expected[i].g, expected[i].b, 70))
            << what << " corner " << i << ": " << got[i].r << " " << got[i].g << " " << got[i].b;
}

TEST(Probe, CubePerspDragRotates) {
    const Rgb blue{0, 0, 255}, green{0, 255, 0}, cyan{0, 255, 255}, red{255, 0, 0}, magenta{255, 0, 255},
        yellow{255, 255, 0}, white{255, 255, 255};
    // Head-on, the near face (z = 1) shows corners 1 3 7 5: green, red, white, yellow.
    ExpectCorners(Render("cube-persp", "", 512, 256, 1, kHeadOn), {green, yellow, white, red}, "head-on");
    // Dragging right 300 pixels turns it 90 degrees about Y: the x = -1 face comes round to the front.
    ExpectCorners(Render("cube-persp", "", 512, 256, 1, kHeadOn + Drag(100, 100, 300, 0, .8)),
                  {blue, green, red, cyan}, "dragged right");
    // Dragging up 300 pixels turns it about X: the bottom face (y = -1) comes up to the front.
    ExpectCorners(Render("cube-persp", "", 512, 256, 1, kHeadOn + Drag(100, 50, 0, 300, .8)),
                  {blue, magenta, yellow, green}, "dragged up");
    // A drag there and back is no rotation at all.
    Image back = Render("cube-persp", "", 512, 256, 1,
                        kHeadOn + Drag(100, 100, 60, 0, .7) + Drag(100, 100, -60, 0, .85));
    EXPECT_LT(MeanDifference(back, Render("cube-persp", "", 512, 256, 1, kHeadOn)), .05);
}

TEST(Probe, CubePerspShiftDragMovesWithCursor) {
    Extent before = Left(Render("cube-persp", "", 512, 256, 1, kHeadOn));
    Extent after = Left(Render("cube-persp", "", 512, 256, 1, kHeadOn + Drag(60, 128, 40, 20, .8, "shift")));
    // The cube's centre follows the cursor; its near face, a little closer, moves by 1/.95 as much.
    EXPECT_NEAR(after.CentreX() - before.CentreX(), 40 / .95, 2);
    EXPECT_NEAR(after.CentreY() - before.CentreY(), 20 / .95, 2);
    EXPECT_NEAR(after.Height(), before.Height(), 1);
}

}  // namespace
}  // namespace abinitio::test

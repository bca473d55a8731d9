// Probes of chapter 8's picture. cube-camera: the cube of exercise 7.6 through the Camera class —
// the same solid-left / outlined-right picture as cube-persp from the same starting view; the
// camera gets one viewport's size; drags (in either viewport), the wheel and F change the view.
#include <cmath>

#include "abinitio/DemoRunner.h"
#include "probes/Cube.h"

namespace abinitio::test {
namespace {

using namespace probes;

PROBE_TEST("cube-camera", CubeCameraShowsCubePerspsPicture) {
    // The camera starts with cube-persp's initial view: the pictures agree, at two window shapes.
    for (auto [w, h] : {std::pair{512, 256}, std::pair{300, 300}}) {
        Image camera = Render("cube-camera", "", w, h, 1), persp = Render("cube-persp", "", w, h, 1);
        ASSERT_FALSE(camera.Empty());
        EXPECT_LT(MeanDifference(camera, persp), .5) << w << "x" << h;
        Extent solid = Left(camera), lines = Right(camera);
        EXPECT_GT(solid.Fill(), .65f) << "solid on the left";
        // Outlined on the right: at these sizes the 5-pixel lines cover about half their box.
        EXPECT_LT(lines.Fill(), solid.Fill() - .25f) << "outlined on the right";
        EXPECT_NEAR(lines.Width(), solid.Width() + 5, 3);  // lines reach 2.5 pixels past each side
        EXPECT_NEAR(solid.CentreX(), w / 4.0, 12);
        EXPECT_NEAR(lines.CentreX(), 3 * w / 4.0, 12);
    }
}

TEST(Probe, CubeCameraDragRotates) {
    Image still = Render("cube-camera", "", 512, 256, 1);
    // A drag across the left viewport's arcball turns the cube: the picture changes, the cube stays put.
    Image turned = Render("cube-camera", "", 512, 256, 1, Drag(128, 128, 40, 0));
    ASSERT_FALSE(turned.Empty());
    EXPECT_GT(MeanDifference(still, turned), .5);
    EXPECT_NEAR(Left(turned).CentreX(), Left(still).CentreX(), 8);
    // The same drag in the right viewport does exactly the same: the camera sees viewport coordinates.
    EXPECT_EQ(MeanDifference(turned, Render("cube-camera", "", 512, 256, 1, Drag(128 + 256, 128, 40, 0))), 0);
    // An arcball drag that comes back to where it started is no rotation.
    std::string there = "0.1 down 128 128; 0.2 move 168 150; 0.3 move 128 128; 0.4 up 128 128";
    EXPECT_LT(MeanDifference(still, Render("cube-camera", "", 512, 256, 1, there)), .05);
    // Dragging right further brings the cube's left (x = -1) face round into view: its blue
    // corner shows at the left of the silhouette, where the start view has hardly any blue.
    auto blueLeft = [](const Image &image) {
        Extent e = Left(image);
        int n = 0;
        for (int y = e.y0; y <= e.y1; y++)
            for (int x = e.x0; x < e.x0 + e.Width() / 3; x++) {
                Rgb p = Pixel(image, x, y);
                n += p.b > 150 && p.r < 100;
            }
        return n;
    };
    Image further = Render("cube-camera", "", 512, 256, 1, Drag(128, 128, 80, 0));
    EXPECT_GT(blueLeft(further), blueLeft(still) + 40) << blueLeft(further) << " vs " << blueLeft(still);
}

TEST(Probe, CubeCameraShiftDragMovesWithCursor) {
    Extent before = Left(Render("cube-camera", "", 512, 256, 1));
    Extent after = Left(Render("cube-camera", "", 512, 256, 1, Drag(60, 128, 30, -20, .1, "shift")));
    // The cube's centre follows the cursor; its near corner, a little closer, moves a little more.
    EXPECT_NEAR(after.CentreX() - before.CentreX(), 30, 4);
    EXPECT_NEAR(after.CentreY() - before.CentreY(), -20, 4);
}

TEST(Probe, CubeCameraWheelDolliesAndFovWidens) {
    Extent base = Left(Render("cube-camera", "", 512, 256, 1));
    Extent nearer = Left(Render("cube-camera", "", 512, 256, 1, "0.1 wheel 1; 0.2 wheel 1"));
    Extent farther = Left(Render("cube-camera", "", 512, 256, 1, "0.1 wheel -1; 0.2 wheel -1"));
    Extent wider = Left(Render("cube-camera", "", 512, 256, 1, Presses("F", 2)));
    // The wheel moves the cube .1 a step along the view: from 1 to .8 or 1.2 away.
    EXPECT_NEAR(double(nearer.Height()) / base.Height(), 1 / .8, .08);
    EXPECT_NEAR(double(farther.Height()) / base.Height(), 1 / 1.2, .06);
    // Two F presses: 30 to 40 degrees; the cube shrinks by tan(15)/tan(20).
    EXPECT_NEAR(double(wider.Height()) / base.Height(),
                std::tan(15 * 3.14159265 / 180) / std::tan(20 * 3.14159265 / 180), .05);
    // The field of view stays within [5, 150].
    EXPECT_EQ(MeanDifference(Render("cube-camera", "", 256, 128, 1, Presses("F", 24)),
                             Render("cube-camera", "", 256, 128, 1, Presses("F", 28))),
              0);
}

TEST(Probe, CubeCameraStretchChangesShape) {
    Extent base = Left(Render("cube-camera", "", 512, 256, 1));
    Extent stretched = Left(Render("cube-camera", "", 512, 256, 1, Presses("S", 6)));
    // Turned 30 degrees about Y, a longer z axis widens the silhouette more than it heightens it.
    EXPECT_GT(stretched.Width(), base.Width() * 1.15);
    EXPECT_LT(double(stretched.Height()) / base.Height(), double(stretched.Width()) / base.Width());
}

// Starts a demo at one size, resizes it as a window would, and reads the frame at the new size.
Image RenderAfterResize(const std::string &id, int w0, int h0, int w, int h) {
    std::string error;
    EXPECT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    ResetGLErrorCount();
    Image image;
    {
        RenderTarget small, target;
        EXPECT_TRUE(small.Create(w0, h0, 4, &error)) << error;
        SetDefaultFramebuffer(small.DrawFramebuffer());
        DemoRunner runner;
        EXPECT_TRUE(runner.Start(*FindDemo(id), "", w0, h0, &error)) << error;
        runner.Display(.5);
        EXPECT_TRUE(target.Create(w, h, 4, &error)) << error;
        SetDefaultFramebuffer(target.DrawFramebuffer());
        runner.Resize(w, h);
        runner.Display(1);
        glFinish();
        image = target.Read();
    }
    SetDefaultFramebuffer(0);
    EXPECT_EQ(GLErrorCount(), 0);
    return image;
}

// After a resize each viewport is the new half window and the aspect ratio follows it: the
// picture is the one a demo started at that size draws (the camera demos depend on Resize).
TEST(Probe, CubeDemosStayRightAfterResize) {
    for (const char *id : {"cube-persp", "cube-camera", "faceted-cube"}) {
        Image resized = RenderAfterResize(id, 300, 300, 512, 256);
        ASSERT_FALSE(resized.Empty()) << id;
        EXPECT_LT(MeanDifference(resized, Render(id, "", 512, 256, 1)), .01) << id;
    }
}

}  // namespace
}  // namespace abinitio::test

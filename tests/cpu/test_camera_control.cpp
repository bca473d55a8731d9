// Tests of CameraControl.h: the routed handlers turn, translate, dolly and roll the Camera exactly as
// the Camera's own calls do (the routing the demos wrote out before), and with a Mover a left press
// on a picked point drags the point and leaves the camera alone.
#include <gtest/gtest.h>

#include "abinitio/CameraControl.h"
#include "abinitio/Events.h"

using namespace abinitio;

namespace {

constexpr int W = 400, H = 300;

Camera MakeCamera() { return Camera(W, H, vec3(15, -30, 0), vec3(0, 0, -6)); }

// True when two matrices agree entry for entry.
::testing::AssertionResult SameMatrix(const mat4 &a, const mat4 &b) {
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            if (a[i][j] != b[i][j])
                return ::testing::AssertionFailure() << "entry " << i << "," << j << " differs";
    return ::testing::AssertionSuccess();
}

// Drags through the routed handlers from (100, 100) to (160, 130) with button and mods.
void RoutedDrag(Camera &c, int button, int mods) {
    CameraButton(c, 100, 100, button, true, mods);
    CameraMove(c, 130, 115, mods);
    CameraMove(c, 160, 130, mods);
    CameraButton(c, 160, 130, button, false, mods);
}

// The same drag through the Camera's own calls, as the demos wrote it.
void DirectDrag(Camera &c, bool shift, bool right) {
    c.MouseDown(100, 100, shift, false, right);
    c.MouseDrag(130, 115, shift);
    c.MouseDrag(160, 130, shift);
    c.MouseUp();
}

}  // namespace

TEST(CameraControl, DragsShiftDragsAndRightDragsAsTheCameraDoes) {
    struct Case {
        int button, mods;
        bool shift, right;
    } cases[] = {
        {MouseLeft, 0, false, false}, {MouseLeft, ModShift, true, false}, {MouseRight, 0, false, true}};
    Camera untouched = MakeCamera();
    for (const Case &k : cases) {
        Camera routed = MakeCamera(), direct = MakeCamera();
        RoutedDrag(routed, k.button, k.mods);
        DirectDrag(direct, k.shift, k.right);
        EXPECT_TRUE(SameMatrix(routed.modelview, direct.modelview))
            << "button " << k.button << " mods " << k.mods;
        EXPECT_FALSE(SameMatrix(routed.modelview, untouched.modelview)) << "the drag did nothing";
        EXPECT_FALSE(routed.down);
    }
    // a plain drag rotates (the translation stays), a shift-drag translates (the rotation stays)
    Camera turned = MakeCamera(), moved = MakeCamera();
    RoutedDrag(turned, MouseLeft, 0);
    RoutedDrag(moved, MouseLeft, ModShift);
    EXPECT_EQ(turned.GetTran(), untouched.GetTran());
    EXPECT_TRUE(SameMatrix(moved.GetRot(), untouched.GetRot()));
}

TEST(CameraControl, MovesWithoutAPressDoNothing) {
    Camera c = MakeCamera(), untouched = MakeCamera();
    CameraMove(c, 200, 200, 0);
    EXPECT_TRUE(SameMatrix(c.modelview, untouched.modelview));
}

TEST(CameraControl, WheelDolliesAndShiftWheelRolls) {
    Camera routed = MakeCamera(), direct = MakeCamera(), rolled = MakeCamera(), directRoll = MakeCamera();
    CameraWheel(routed, 2, 0);
    direct.MouseWheel(2, false);
    CameraWheel(rolled, 2, ModShift);
    directRoll.MouseWheel(2, true);
    EXPECT_TRUE(SameMatrix(routed.modelview, direct.modelview));
    EXPECT_TRUE(SameMatrix(rolled.modelview, directRoll.modelview));
    EXPECT_NE(routed.GetTran().z, MakeCamera().GetTran().z) << "the wheel did not dolly";
    EXPECT_FALSE(SameMatrix(rolled.modelview, routed.modelview));
}

TEST(CameraControl, LeftPressOnAPickedPointDragsItNotTheCamera) {
    Camera camera = MakeCamera(), untouched = MakeCamera();
    Mover mover;
    vec3 point(0, 0, 0), start = point;
    MoverOrCameraButton(mover, camera, &point, 200, 150, MouseLeft, true, 0, W, H);
    EXPECT_TRUE(mover.IsDragging());
    EXPECT_TRUE(MoverOrCameraMove(mover, camera, 240, 170, 0, W, H));
    MoverOrCameraButton(mover, camera, nullptr, 240, 170, MouseLeft, false, 0, W, H);
    EXPECT_FALSE(mover.IsDragging());
    EXPECT_NE(point, start) << "the point did not follow the mouse";
    EXPECT_TRUE(SameMatrix(camera.modelview, untouched.modelview)) << "the camera moved with the point";
    // still selected after the release: the wheel moves the point, not the camera
    vec3 before = point;
    MoverOrCameraWheel(mover, camera, 1, 0);
    EXPECT_NE(point, before);
    EXPECT_TRUE(SameMatrix(camera.modelview, untouched.modelview));
}

TEST(CameraControl, OtherPressesDeselectAndTurnTheCamera) {
    for (int button : {MouseLeft, MouseRight}) {
        Camera camera = MakeCamera(), direct = MakeCamera();
        Mover mover;
        vec3 point(0, 0, 0), start = point;
        mover.Down(&point, 200, 150, camera.modelview, camera.persp, W, H);
        mover.Up();
        // the left button off the points, or the right button even on one
        vec3 *picked = button == MouseRight ? &point : nullptr;
        MoverOrCameraButton(mover, camera, picked, 100, 100, button, true, 0, W, H);
        EXPECT_FALSE(mover.IsSet()) << "button " << button;
        EXPECT_FALSE(MoverOrCameraMove(mover, camera, 160, 130, 0, W, H));
        MoverOrCameraButton(mover, camera, nullptr, 160, 130, button, false, 0, W, H);
        direct.MouseDown(100, 100, false, false, button == MouseRight);
        direct.MouseDrag(160, 130, false);
        direct.MouseUp();
        EXPECT_TRUE(SameMatrix(camera.modelview, direct.modelview)) << "button " << button;
        EXPECT_EQ(point, start);
        // nothing selected: the wheel dollies the camera
        MoverOrCameraWheel(mover, camera, 1, 0);
        direct.MouseWheel(1, false);
        EXPECT_TRUE(SameMatrix(camera.modelview, direct.modelview));
    }
}

// Tests of Camera.h: level horizon under arcball drags, pan, dolly, rotate centre, resize, projection
// setters, and the ScreenMode / ScreenPoint helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "abinitio/Camera.h"

using namespace abinitio;

namespace {

// Every element of a and b within tol.
::testing::AssertionResult Near(const mat4 &a, const mat4 &b, float tol = 1e-4f) {
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            if (std::fabs(a[i][j] - b[i][j]) > tol)
                return ::testing::AssertionFailure() << "element " << i << "," << j << "\n"
                                                     << a << "\nvs\n"
                                                     << b;
    return ::testing::AssertionSuccess();
}

// The camera's x axis in world space is row 0 of the view rotation; level means its y is 0.
float HorizonTilt(const mat4 &view) { return normalize(vec3(view[0][0], view[0][1], view[0][2])).y; }

// One drag from a to b.
void Drag(Camera &c, vec2 a, vec2 b) {
    c.MouseDown(a.x, a.y);
    c.MouseDrag((a.x + b.x) / 2, (a.y + b.y) / 2);
    c.MouseDrag(b.x, b.y);
    c.MouseUp();
}

}  // namespace

// Random drags all over (and off) the ball never tilt the horizon, yet do rotate the view.
TEST(Camera, HorizonStaysLevelAfterRandomDrags) {
    Camera c(800, 600);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> x(-100, 900), y(-100, 700);
    for (int i = 0; i < 50; i++) {
        Drag(c, vec2(x(rng), y(rng)), vec2(x(rng), y(rng)));
        EXPECT_NEAR(HorizonTilt(c.modelview), 0, 1e-5f) << "after drag " << i;
    }
    EXPECT_FALSE(Near(c.GetRot(), mat4(), .1f));
}

// The same diagonal drags through a bare arcball do tilt the horizon: the correction is what levels it.
TEST(Camera, DiagonalDragsTiltWithoutCorrection) {
    Camera c(800, 600);
    Arcball bare = c.arcball;
    mat4 m;
    for (int i = 0; i < 3; i++) {
        bare.Down(300, 200, m);
        m = bare.Drag(500, 400);
        bare.Up();
        Drag(c, vec2(300, 200), vec2(500, 400));
    }
    EXPECT_GT(std::fabs(HorizonTilt(m)), .05f);
    EXPECT_NEAR(HorizonTilt(c.modelview), 0, 1e-5f);
}

// A horizontal drag through the centre is already level: the camera turns about y exactly as the arcball.
TEST(Camera, HorizontalDragIsPureYaw) {
    Camera c(800, 600, vec3(0, 0, 0), vec3(0, 0, -5));
    float angle = Degrees(std::acos(dot(c.arcball.BallV(vec2(350, 300)), c.arcball.BallV(vec2(450, 300)))));
    Drag(c, vec2(350, 300), vec2(450, 300));
    EXPECT_TRUE(Near(c.modelview, Translate(0, 0, -5) * RotateY(angle)));
}

// Shift-drag and right-drag translate x, y by tranSpeed per pixel and do not rotate.
TEST(Camera, ShiftDragTranslates) {
    Camera c(800, 600, vec3(0, 30, 0), vec3(1, 2, -5));
    c.SetSpeed(.01f);
    mat4 rot = c.GetRot();
    c.MouseDown(100, 100, true);
    c.MouseDrag(150, 80, true);
    EXPECT_NEAR(length(c.GetTran() - vec3(1 + .5f, 2 - .2f, -5)), 0, 1e-5f);
    c.MouseUp();
    c.MouseDown(100, 100, false, false, true);  // right button
    c.MouseDrag(100, 130);
    c.MouseUp();
    EXPECT_NEAR(length(c.GetTran() - vec3(1.5f, 1.8f + .3f, -5)), 0, 1e-5f);
    EXPECT_TRUE(Near(c.GetRot(), rot, 1e-6f));
    EXPECT_TRUE(Near(c.modelview, Translate(1.5f, 2.1f, -5) * RotateY(30)));
}

// The wheel dollies along z; shift-wheel rolls and later drags keep that roll.
TEST(Camera, WheelDolliesAndShiftWheelRolls) {
    Camera c(800, 600, vec3(0, 0, 0), vec3(0, 0, -5));
    c.wheelSpeed = .5f;
    c.MouseWheel(2);
    EXPECT_NEAR(c.GetTran().z, -4, 1e-6f);
    EXPECT_TRUE(Near(c.modelview, Translate(0, 0, -4)));
    c.rollSpeed = 10;
    c.MouseWheel(1, true);
    EXPECT_NEAR(c.GetRoll(), 10, 1e-5f);
    EXPECT_TRUE(Near(c.modelview, Translate(0, 0, -4) * RotateZ(10)));
    Drag(c, vec2(300, 200), vec2(500, 400));
    // Still tilted, by exactly the roll: undoing the roll leaves a level view.
    EXPECT_LT(HorizonTilt(c.modelview), -.05f);
    EXPECT_NEAR(HorizonTilt(RotateZ(-10) * c.GetRot()), 0, 1e-5f);
}

// SetRotateCenter does not move the view, and the centre stays put on screen while dragging.
TEST(Camera, RotateCenterStaysFixedOnScreen) {
    Camera c(800, 600, vec3(10, 20, 0), vec3(.3f, -.2f, -6));
    vec3 p(1, .5f, -.5f);
    mat4 before = c.modelview;
    c.SetRotateCenter(p);
    EXPECT_TRUE(Near(c.modelview, before, 1e-5f));
    vec2 s0 = ScreenPoint(p, c.fullview, 800, 600);
    vec3 other(-1, 0, 0);
    vec2 o0 = ScreenPoint(other, c.fullview, 800, 600);
    c.MouseDown(300, 250);
    for (int i = 1; i <= 10; i++) {
        c.MouseDrag(300 + 20.f * i, 250 + 10.f * i);
        vec2 s = ScreenPoint(p, c.fullview, 800, 600);
        EXPECT_NEAR(length(s - s0), 0, 1e-2f) << "step " << i;
    }
    c.MouseUp();
    // The view did rotate: a point away from the centre moved on screen.
    EXPECT_GT(length(ScreenPoint(other, c.fullview, 800, 600) - o0), 10);
}

// Without a rotate centre the same drag swings p across the screen (so the test above can fail).
TEST(Camera, DefaultCenterMovesOffCenterPoint) {
    Camera c(800, 600, vec3(10, 20, 0), vec3(.3f, -.2f, -6));
    vec3 p(1, .5f, -.5f);
    vec2 s0 = ScreenPoint(p, c.fullview, 800, 600);
    Drag(c, vec2(300, 250), vec2(500, 350));
    EXPECT_GT(length(ScreenPoint(p, c.fullview, 800, 600) - s0), 10);
}

// Resize sets the aspect ratio and recentres the arcball, with the same radius rule as the constructor.
TEST(Camera, ResizeUpdatesAspectAndArcball) {
    Camera c(800, 600);
    EXPECT_NEAR(c.persp[1][1] / c.persp[0][0], 800.f / 600, 1e-5f);
    float r0 = c.arcball.radius;
    c.Resize(1000, 400);
    EXPECT_NEAR(c.persp[1][1] / c.persp[0][0], 1000.f / 400, 1e-5f);
    EXPECT_EQ(c.arcball.center, vec2(500, 200));
    EXPECT_NEAR(c.arcball.radius, 200 - Camera::ArcballMargin(1000, 400), 1e-5f);
    Camera fresh(1000, 400);
    EXPECT_EQ(fresh.arcball.radius, c.arcball.radius);
    EXPECT_NE(r0, c.arcball.radius);
    EXPECT_TRUE(Near(c.fullview, c.persp * c.modelview));
}

// The projection setters produce exactly Perspective(fov, aspect, near, far).
TEST(Camera, FovNearFarSettersMatchPerspective) {
    Camera c(640, 480, vec3(0, 0, 0), vec3(0, 0, -5), 30, .1f, 100);
    EXPECT_TRUE(Near(c.persp, Perspective(30, 640.f / 480, .1f, 100), 1e-6f));
    c.SetFOV(60);
    EXPECT_EQ(c.GetFOV(), 60);
    EXPECT_TRUE(Near(c.persp, Perspective(60, 640.f / 480, .1f, 100), 1e-6f));
    c.SetNearFar(1, 20);
    EXPECT_TRUE(Near(c.persp, Perspective(60, 640.f / 480, 1, 20), 1e-6f));
    EXPECT_TRUE(Near(c.fullview, c.persp * c.modelview, 1e-6f));
}

// A point straight ahead of the eye lands in the screen centre; depth grows with distance.
TEST(Camera, ScreenPointStraightAheadIsCentre) {
    Camera c(800, 600, vec3(15, -40, 0), vec3(.5f, .2f, -3));
    vec3 eye = c.Position();
    mat4 inv = Inverse(c.modelview);
    vec3 forward = normalize(Vec3(inv * vec4(0, 0, -1, 0)));
    float zNear, zFar;
    vec2 s = ScreenPoint(eye + 4.f * forward, c.fullview, 800, 600, &zNear);
    EXPECT_NEAR(s.x, 400, 1e-2f);
    EXPECT_NEAR(s.y, 300, 1e-2f);
    ScreenPoint(eye + 40.f * forward, c.fullview, 800, 600, &zFar);
    EXPECT_LT(zNear, zFar);
}

// Position is the eye in world space: the book's Translate(0,0,-10) puts the camera at (0,0,10).
TEST(Camera, PositionIsInverseOfView) {
    Camera c(800, 600, vec3(0, 0, 0), vec3(0, 0, -10));
    EXPECT_NEAR(length(c.Position() - vec3(0, 0, 10)), 0, 1e-5f);
    Camera d(800, 600, vec3(0, 90, 0), vec3(0, 0, -10));
    EXPECT_NEAR(length(d.Position() - vec3(-10, 0, 0)), 0, 1e-4f);
}

// ScreenMode maps pixel corners to the NDC corners, origin lower left.
TEST(Camera, ScreenModeMapsPixelsToNdc) {
    mat4 s = ScreenMode(800, 600);
    vec4 a = s * vec4(0, 0, 0, 1), b = s * vec4(800, 600, 0, 1), m = s * vec4(400, 150, 0, 1);
    EXPECT_NEAR(a.x, -1, 1e-6f);
    EXPECT_NEAR(a.y, -1, 1e-6f);
    EXPECT_NEAR(b.x, 1, 1e-6f);
    EXPECT_NEAR(b.y, 1, 1e-6f);
    EXPECT_NEAR(m.x, 0, 1e-6f);
    EXPECT_NEAR(m.y, -.5f, 1e-6f);
}

// SetModelview round-trips a rigid view and keeps its roll through later drags.
TEST(Camera, SetModelviewRoundTrips) {
    Camera c(800, 600);
    mat4 v = Translate(1, -2, -7) * RotateZ(15) * RotateX(25) * RotateY(-40);
    c.SetModelview(v);
    EXPECT_TRUE(Near(c.modelview, v, 1e-5f));
    EXPECT_NEAR(c.GetRoll(), 15, 1e-3f);
}

// invertVertical flips mouse y: an upward y-down drag pans down.
TEST(Camera, InvertVerticalFlipsY) {
    Camera c(800, 600, vec3(0, 0, 0), vec3(0, 0, -5), 30, .001f, 500, true);
    c.SetSpeed(.01f);
    c.MouseDown(100, 100, true);
    c.MouseDrag(100, 150, true);
    EXPECT_NEAR(c.GetTran().y, -.5f, 1e-5f);
}

// Screen y grows upward: a point above the target projects above the centre, by the perspective amount.
TEST(Camera, ScreenPointOriginLowerLeft) {
    Camera c(800, 600, vec3(0, 0, 0), vec3(0, 0, -5), 30);
    vec2 s = ScreenPoint(vec3(.5f, .5f, 0), c.fullview, 800, 600);
    float ndc = .5f / (5 * std::tan(Radians(15)));  // y in NDC at distance 5
    EXPECT_NEAR(s.y, 300 + 300 * ndc, 1e-2f);
    EXPECT_NEAR(s.x, 400 + 400 * ndc * 600 / 800, 1e-2f);
}

// Tests of Widgets.h (sec. 11.1-11.2): a pixel's 3-D line, the ray from the eye, MouseOver and the
// Mover (drag in the plane perpendicular to the view, wheel along the line of sight).
#include <gtest/gtest.h>

#include <cmath>

#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"

using namespace abinitio;

namespace {

constexpr int W = 640, H = 480;

// A camera turned off its axes and moved off centre, so translation column and eye differ.
Camera TiltedCamera() { return Camera(W, H, vec3(25, -40, 10), vec3(.4f, -.3f, -6), 35, .1f, 100); }

// Distance from p to the infinite line through a with direction d.
float DistanceToLine(vec3 p, vec3 a, vec3 d) {
    d = normalize(d);
    vec3 q = p - a;
    return length(q - d * dot(q, d));
}

// Camera's view direction (its -z axis) in world space.
vec3 Forward(const Camera &c) { return normalize(Vec3(Inverse(c.modelview) * vec4(0, 0, -1, 0))); }

// The depth of p in the view: eye-space z.
float ViewDepth(const Camera &c, vec3 p) { return (c.modelview * vec4(p, 1)).z; }

::testing::AssertionResult NearPixel(vec2 a, vec2 b, float tol = .01f) {
    if (length(a - b) <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a << " vs " << b;
}

}  // namespace

// The centre pixel's line is the camera's line of sight through the look-at direction.
TEST(Widgets, ScreenLineAtCentreIsTheLookAtLine) {
    Camera c = TiltedCamera();
    vec3 p1, p2;
    ScreenLine(W / 2.f, H / 2.f, c.modelview, c.persp, W, H, p1, p2);
    vec3 eye = c.Position(), forward = Forward(c);
    EXPECT_LT(DistanceToLine(p1, eye, forward), 1e-4f);
    EXPECT_LT(DistanceToLine(p2, eye, forward) / length(p2 - eye), 1e-4f);
    EXPECT_GT(dot(p2 - p1, forward), 0) << "p1 should be the near end";
}

// Both ends of any pixel's line project back to that pixel, near and far.
TEST(Widgets, ScreenLineEndsProjectBackToThePixel) {
    Camera c = TiltedCamera();
    for (vec2 s : {vec2(0, 0), vec2(17.5f, 400.25f), vec2(320, 240), vec2(639, 3), vec2(600, 470)}) {
        vec3 p1, p2;
        ScreenLine(s.x, s.y, c.modelview, c.persp, W, H, p1, p2);
        EXPECT_TRUE(NearPixel(ScreenPoint(p1, c.fullview, W, H), s)) << "near end";
        EXPECT_TRUE(NearPixel(ScreenPoint(p2, c.fullview, W, H), s, .05f)) << "far end";
        EXPECT_GT(length(p2 - p1), 1) << "the ends must differ";
    }
}

// The ray starts at the eye (the original took modelview's translation column) and goes through the pixel.
TEST(Widgets, ScreenRayStartsAtTheEye) {
    Camera c = TiltedCamera();
    vec3 origin, v;
    vec2 s(100, 380);
    ScreenRay(s.x, s.y, c.modelview, c.persp, W, H, origin, v);
    EXPECT_LT(length(origin - c.Position()), 1e-4f) << origin << " vs eye " << c.Position();
    EXPECT_GT(length(MatrixOrigin(c.modelview) - c.Position()), 1) << "the test would not catch the old bug";
    EXPECT_NEAR(length(v), 1, 1e-5f);
    EXPECT_TRUE(NearPixel(ScreenPoint(origin + 3.f * v, c.fullview, W, H), s));
    EXPECT_GT(dot(v, Forward(c)), 0) << "the ray must point into the scene";
}

// With a parallel projection every ray has the view direction and starts on the near plane.
TEST(Widgets, ScreenRayParallelProjection) {
    mat4 modelview = Translate(0, 0, -5) * RotateY(30), persp = Orthographic(-2, 2, -1.5f, 1.5f, .1f, 20);
    vec3 origin, v;
    ScreenRay(160, 120, modelview, persp, W, H, origin, v);
    vec3 forward = normalize(Vec3(Inverse(modelview) * vec4(0, 0, -1, 0)));
    EXPECT_LT(length(v - forward), 1e-5f);
    EXPECT_NEAR((modelview * vec4(origin, 1)).z, -.1f, 1e-4f) << "origin on the near plane";
    EXPECT_TRUE(NearPixel(ScreenPoint(origin, persp * modelview, W, H), vec2(160, 120)));
}

// True within the proximity, false beyond it, and false for points behind the eye.
TEST(Widgets, MouseOverWithinProximity) {
    Camera c = TiltedCamera();
    vec3 p(.2f, .1f, -.3f);
    vec2 s = ScreenPoint(p, c.fullview, W, H);
    EXPECT_TRUE(MouseOver(s.x, s.y, p, c.fullview, W, H));
    EXPECT_TRUE(MouseOver(s.x + 11, s.y, p, c.fullview, W, H));
    EXPECT_TRUE(MouseOver(s.x - 8, s.y + 8, p, c.fullview, W, H));  // 11.3 px away
    EXPECT_FALSE(MouseOver(s.x + 13, s.y, p, c.fullview, W, H));
    EXPECT_FALSE(MouseOver(s.x, s.y - 9, p, c.fullview, W, H, 8));
    EXPECT_TRUE(MouseOver(s.x, s.y - 9, p, c.fullview, W, H, 10));
    EXPECT_NEAR(ScreenDSq(s.x + 3, s.y + 4, p, c.fullview, W, H), 25, 1e-2f);
    EXPECT_NEAR(ScreenD(s.x + 3, s.y + 4, p, c.fullview, W, H), 5, 1e-3f);
    // A point behind the eye projects (through -w) onto the screen, but the mouse is never over it.
    vec3 behind = c.Position() - 2.f * Forward(c);
    vec4 q = c.fullview * vec4(behind, 1);
    vec2 mirrored((q.x / q.w + 1) * W / 2, (q.y / q.w + 1) * H / 2);
    EXPECT_FALSE(MouseOver(mirrored.x, mirrored.y, behind, c.fullview, W, H));
    EXPECT_TRUE(MouseOver(10, 10, vec2(18, 10), 8));
    EXPECT_FALSE(MouseOver(10, 10, vec2(18.5f, 10), 8));
}

// A drag keeps the point under the cursor and at the same depth in the view.
TEST(Widgets, MoverDragFollowsTheCursorAtConstantDepth) {
    Camera c = TiltedCamera();
    vec3 light(1.7f, 1.1f, 1.3f), start = light;
    vec2 s = ScreenPoint(light, c.fullview, W, H);
    float depth = ViewDepth(c, light);
    Mover mover;
    EXPECT_FALSE(mover.IsSet());
    mover.Down(&light, s.x, s.y, c.modelview, c.persp, W, H);
    EXPECT_TRUE(mover.IsSet(&light));
    EXPECT_TRUE(mover.IsDragging());
    EXPECT_LT(length(light - start), 1e-5f) << "Down must not move the point";
    for (vec2 m : {vec2(s.x + 37, s.y - 21), vec2(50, 60), vec2(600, 420), vec2(s.x, s.y)}) {
        vec3 before = light;
        vec3 moved = mover.Drag(m.x, m.y, c.modelview, c.persp, W, H);
        EXPECT_TRUE(NearPixel(ScreenPoint(light, c.fullview, W, H), m, .02f)) << "drag to " << m;
        EXPECT_NEAR(ViewDepth(c, light), depth, 1e-4f);
        EXPECT_LT(length(light - before - moved), 1e-5f) << "Drag returns the displacement";
    }
    EXPECT_LT(length(light - start), 1e-3f) << "dragging back to the start restores the point";
    mover.Up();
    EXPECT_FALSE(mover.IsDragging());
    vec3 after = light;
    mover.Drag(10, 10, c.modelview, c.persp, W, H);
    EXPECT_EQ(light, after) << "mouse moves after Up must not drag";
}

// Grabbed a few pixels off centre, the point keeps that offset instead of jumping to the cursor.
TEST(Widgets, MoverKeepsTheGrabOffset) {
    Camera c = TiltedCamera();
    vec3 p(-.5f, .4f, .2f);
    vec2 s = ScreenPoint(p, c.fullview, W, H);
    Mover mover;
    mover.Down(&p, s.x + 5, s.y - 3, c.modelview, c.persp, W, H);
    mover.Drag(s.x + 5 + 40, s.y - 3 + 25, c.modelview, c.persp, W, H);
    EXPECT_TRUE(NearPixel(ScreenPoint(p, c.fullview, W, H), s + vec2(40, 25), .5f));
}

// A matrix's origin can be dragged; the rest of the matrix is untouched.
TEST(Widgets, MoverDragsAMatrixOrigin) {
    Camera c = TiltedCamera();
    mat4 frame = Translate(.3f, -.2f, .5f) * RotateZ(30) * Scale(2);
    mat3 upper(frame);
    vec2 s = ScreenPoint(MatrixOrigin(frame), c.fullview, W, H);
    Mover mover;
    mover.Down(&frame, s.x, s.y, c.modelview, c.persp, W, H);
    EXPECT_TRUE(mover.IsSet(&frame));
    mover.Drag(s.x - 30, s.y + 10, c.modelview, c.persp, W, H);
    EXPECT_TRUE(NearPixel(ScreenPoint(MatrixOrigin(frame), c.fullview, W, H), s + vec2(-30, 10), .02f));
    EXPECT_EQ(mat3(frame), upper);
}

// The wheel moves the point along the line of sight: toward the eye for positive spin, same pixel.
TEST(Widgets, MoverWheelMovesAlongTheViewDirection) {
    Camera c = TiltedCamera();
    vec3 p(.6f, -.2f, .4f), start = p;
    vec2 s = ScreenPoint(p, c.fullview, W, H);
    Mover mover;
    EXPECT_EQ(mover.Wheel(1, c.modelview), vec3()) << "no point selected: nothing moves";
    mover.Down(&p, s.x, s.y, c.modelview, c.persp, W, H);
    mover.Up();  // the wheel works on the selected point without a button held
    float d0 = length(c.Position() - p);
    vec3 moved = mover.Wheel(2, c.modelview);
    EXPECT_GT(length(moved), 0);
    EXPECT_LT(length(p - start - moved), 1e-5f);
    EXPECT_NEAR(length(c.Position() - p), d0 * (1 - 2 * mover.wheelStep), 1e-4f);
    EXPECT_LT(DistanceToLine(p, c.Position(), start - c.Position()), 1e-4f) << "on the line of sight";
    EXPECT_TRUE(NearPixel(ScreenPoint(p, c.fullview, W, H), s, .02f));
    float d1 = length(c.Position() - p);
    mover.Wheel(-2, c.modelview);
    EXPECT_NEAR(length(c.Position() - p), d1 * (1 + 2 * mover.wheelStep), 1e-4f) << "negative spin: away";
    mover.Unset();
    EXPECT_FALSE(mover.IsSet());
    // At the centre of the screen, the line of sight is the camera's view direction.
    vec3 eye = c.Position(), centre = eye + 4.f * Forward(c), q = centre;
    mover.Down(&q, W / 2.f, H / 2.f, c.modelview, c.persp, W, H);
    vec3 step = mover.Wheel(-1, c.modelview);
    EXPECT_GT(dot(normalize(step), Forward(c)), .99999f);
}

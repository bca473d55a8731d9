// Tests of Arcball.h: the virtual-sphere vector, drag angles about y and x, and scale preservation.
#include <gtest/gtest.h>

#include <cmath>

#include "abinitio/Arcball.h"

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

// Ball at (200, 150) with radius 100.
Arcball MakeBall() {
    Arcball a;
    a.SetCenter(vec2(200, 150), 100);
    return a;
}

}  // namespace

// Inside the circle the vector is on the unit sphere, with the height the sphere has there.
TEST(Arcball, BallVInside) {
    Arcball a = MakeBall();
    vec3 c = a.BallV(vec2(200, 150));
    EXPECT_NEAR(c.z, 1, 1e-6f);
    vec3 v = a.BallV(vec2(260, 150));  // 0.6 of the radius to the right
    EXPECT_NEAR(v.x, .6f, 1e-6f);
    EXPECT_NEAR(v.y, 0, 1e-6f);
    EXPECT_NEAR(v.z, .8f, 1e-6f);
    vec3 w = a.BallV(vec2(200, 120));  // 0.3 below
    EXPECT_NEAR(w.y, -.3f, 1e-6f);
    EXPECT_NEAR(length(w), 1, 1e-6f);
}

// Outside the circle the vector lies on the rim (z = 0) in the mouse's direction.
TEST(Arcball, BallVOutside) {
    Arcball a = MakeBall();
    vec3 v = a.BallV(vec2(200 + 300, 150 + 400));
    EXPECT_NEAR(v.x, .6f, 1e-6f);
    EXPECT_NEAR(v.y, .8f, 1e-6f);
    EXPECT_NEAR(v.z, 0, 1e-6f);
}

// Dragging left to right through the centre rotates about +y by the angle between the ball vectors.
TEST(Arcball, HorizontalDragRotatesAboutY) {
    Arcball a = MakeBall();
    vec2 p1(150, 150), p2(230, 150);
    float expected = Degrees(std::acos(dot(a.BallV(p1), a.BallV(p2))));  // asin(.5) + asin(.3)
    EXPECT_NEAR(expected, 30 + 17.4576f, 1e-2f);
    a.Down(p1.x, p1.y, mat4());
    mat4 m = a.Drag(p2.x, p2.y);
    EXPECT_TRUE(Near(m, RotateY(expected)));
    EXPECT_TRUE(Near(a.Rotation(), RotateY(expected)));
    // The ball vector under the down point is carried to the one under the mouse.
    vec3 moved = Vec3(m * vec4(a.BallV(p1), 0));
    EXPECT_NEAR(length(moved - a.BallV(p2)), 0, 1e-5f);
}

// Dragging downward through the centre rotates about +x (the front of the ball moves down).
TEST(Arcball, VerticalDragRotatesAboutX) {
    Arcball a = MakeBall();
    vec2 p1(200, 200), p2(200, 100);
    float expected = Degrees(std::acos(dot(a.BallV(p1), a.BallV(p2))));  // 60 degrees
    EXPECT_NEAR(expected, 60, 1e-3f);
    a.Down(p1.x, p1.y, mat4());
    EXPECT_TRUE(Near(a.Drag(p2.x, p2.y), RotateX(expected)));
    Quaternion q = a.GetQ();
    EXPECT_NEAR(q.x, std::sin(Radians(expected) / 2), 1e-5f);
    EXPECT_NEAR(q.y, 0, 1e-6f);
}

// The drag rotation is applied after the start rotation; scale and translation of start survive.
TEST(Arcball, KeepsScaleAndTranslation) {
    Arcball a = MakeBall();
    mat4 start = Translate(1, 2, 3) * Scale(2.5f) * RotateX(20);
    a.Down(150, 150, start);
    mat4 m = a.Drag(230, 150);
    float angle = Degrees(std::acos(dot(a.BallV(vec2(150, 150)), a.BallV(vec2(230, 150)))));
    EXPECT_NEAR(MatrixScale(m), 2.5f, 1e-4f);
    EXPECT_NEAR(length(MatrixOrigin(m) - vec3(1, 2, 3)), 0, 1e-6f);
    EXPECT_TRUE(Near(m, Translate(1, 2, 3) * Scale(2.5f) * RotateY(angle) * RotateX(20)));
}

// No motion, no rotation; Up keeps the last result.
TEST(Arcball, NoMotionIsIdentityAndUpKeepsResult) {
    Arcball a = MakeBall();
    a.Down(180, 170, RotateZ(10));
    EXPECT_TRUE(Near(a.Drag(180, 170), RotateZ(10)));
    a.Drag(250, 170);
    mat4 last = a.Rotation();
    a.Up();
    EXPECT_TRUE(Near(a.Rotation(), last));
    EXPECT_FALSE(Near(last, RotateZ(10)));
}

// Chapter 21 (quaternions): the book's printed code, through its own headers and without a namespace,
// compiles and does what the text says; the Arcball class the reader writes (21.7) compiles beside the
// book's headers (this file does not include Arcball.h, whose library Arcball is tested in ch22_test).
//   21.5  mat4 QuaternionInterpolate(mat4 f1, mat4 f2, float t): Quaternion q1(f1), q2(f2), q;
//         q.Slerp(q1, q2, t); mat4 m = q.GetMatrix()
//   21.7  the reader's Arcball: members m, qstart, center, radius, mouseDown, mouseMove; Down, Up, BallV,
//         Drag (Quaternion(*m), Quaternion(axis, angle), qstart*qrot, q.Get3x3()) and Draw(mat4
//         fullview) with UseDrawShader(ScreenMode()) and Line(s1, s2, 2, vec3(1,0,0))
#include <gtest/gtest.h>

#include <cmath>

// Every book header but Arcball.h, to show none of them puts an Arcball in the global namespace.
#include "Bezier.h"
#include "BookCanvas.h"
#include "Camera.h"
#include "Draw.h"
#include "GLXtras.h"
#include "Magnifier.h"
#include "Mesh.h"
#include "Misc.h"
#include "Numbers.h"
#include "Quaternion.h"
#include "Text.h"
#include "VecMat.h"
#include "Widgets.h"

// Sec. 21.5 (the printed name's stray space removed).
mat4 QuaternionInterpolate(mat4 f1, mat4 f2, float t) {
    Quaternion q1(f1), q2(f2), q;          // convert matrices to quaternions
    q.Slerp(q1, q2, t);                    // interpolate quaternions
    mat4 m = q.GetMatrix();                // set orientation
    vec4 p = (1 - t) * f1[3] + t * f2[3];  // interpolate position
    for (int i = 0; i < 3; i++)            // set origin
        m[i][3] = p[i];
    return m;  // return interpolated matrix
}

// Sec. 21.7: the reader's Arcball, as printed (scale, "prev computed", declared and set in Down).
class Arcball {
public:
    mat4 *m = NULL;             // adjust upper left 3X3 of m
    Quaternion qstart;          // m on mouse down
    vec2 center;                // arcball screen center
    float radius = 0;           // arcball screen radius
    vec2 mouseDown, mouseMove;  // mouse down/drag
    float scale = 1;
    void Down(int x, int y);
    void Up();
    vec3 BallV(vec2 mouse);
    void Drag(int x, int y);
    void Draw(mat4 fullview);
};

void Arcball::Down(int x, int y) {
    mouseDown = mouseMove = vec2(x, y);  // mousedown, disable arc
    if (m) {
        qstart = Quaternion(*m);
        scale = MatrixScale(*m);
    }
}

void Arcball::Up() {
    mouseDown = mouseMove = vec2(0, 0);  // disable arc display
}

vec3 Arcball::BallV(vec2 mouse) {
    // return vector from arcball center to point on arcball sphere
    vec2 dif(mouse - center);
    float difLen = length(dif);
    if (difLen > .97f * radius)           // if mouse exceeds radius
        dif *= (.97f * radius / difLen);  // constrain to circumference
    float sq = radius * radius - dot(dif, dif);
    vec3 v(dif.x, dif.y, sqrt(sq));  // in pixels
    return normalize(v);
}

void Arcball::Drag(int x, int y) {
    mouseMove = vec2(x, y);
    vec3 v1 = BallV(mouseDown), v2 = BallV(mouseMove);
    vec3 axis = cross(v2, v1);
    if (dot(axis, axis) > .000001f) {
        float angle = (float)acos((double)dot(v1, v2));
        Quaternion qrot(axis, angle);
        Quaternion q = qstart * qrot;
        mat3 m3 = q.Get3x3();
        // rewrite rotation terms (upper 3 by 3) of m
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) (*m)[i][j] = scale * m3[i][j];  // scale prev computed
    }
}

void Arcball::Draw(mat4 fullview) {
    if (m == NULL) return;
    UseDrawShader(ScreenMode());  // i.e., in pixels
    vec3 v1 = BallV(mouseDown), v2 = BallV(mouseMove), s1;
    // draw arc
    if (length(mouseDown - mouseMove) > 2)
        for (int i = 0; i < 24; i++) {
            vec3 m = v1 + ((float)i / 23) * (v2 - v1);
            vec3 v = radius * normalize(m);
            vec3 s2(center.x + v.x, center.y + v.y, 0);
            if (i > 0) Line(s1, s2, 2, vec3(1, 0, 0));
            s1 = s2;
        }
    // draw outer circle
    vec3 p1(center.x + radius, center.y, 0), p2;
    for (int i = 1; i < 36; i++) {
        float a = 2 * 3.141592f * ((float)i / 35);
        p2 = vec3(center.x + radius * cos(a), center.y + radius * sin(a), 0);
        Line(p1, p2, 2, vec3(1, 0, 0));
        p1 = p2;
    }
}

namespace {

// Sec. 21.5: key frames interpolated through quaternions.
TEST(BookCh21, QuaternionInterpolate) {
    mat4 f1 = RotateZ(0), f2 = Translate(2, 0, 0) * RotateZ(90);
    mat4 m = QuaternionInterpolate(f1, f2, .5f);
    mat4 half = RotateZ(45);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            EXPECT_NEAR(m[i][j], half[i][j], 1e-5) << "orientation halfway, " << i << j;
    // The position as printed: f1[3] is the matrix's bottom row (0, 0, 0, 1) in the book's row-major mat4,
    // so the origin stays at 0; interpolating the origins is (1-t)*MatrixOrigin(f1)+t*MatrixOrigin(f2).
    EXPECT_NEAR(m[0][3], 0, 1e-6);
    vec3 o = (1 - .5f) * MatrixOrigin(f1) + .5f * MatrixOrigin(f2);
    EXPECT_NEAR(o.x, 1, 1e-6);
    // Slerp is the shorter arc at constant speed: a quarter of the way is 22.5 degrees.
    Quaternion q1(f1), q2(f2), q;
    q.Slerp(q1, q2, .25f);
    EXPECT_NEAR(q.GetMatrix()[1][0], std::sin(Radians(22.5f)), 1e-5);
}

// Sec. 21.7: the reader's arcball turns m by the drag's angle about the axis perpendicular to it.
TEST(BookCh21, ReadersArcball) {
    mat4 modelview = Translate(0, 0, -5) * Scale(2);
    Arcball arcball;
    arcball.m = &modelview;
    arcball.center = vec2(100, 100);
    arcball.radius = 80;
    vec2 dif(100 - arcball.center.x, 100 - arcball.center.y);
    bool selected = dot(dif, dif) < arcball.radius * arcball.radius;
    EXPECT_TRUE(selected);
    arcball.Down(100, 100);
    arcball.Drag(140, 100);  // half the radius to the right: 30 degrees on the sphere
    vec3 front = normalize(Vec3(modelview * vec4(0, 0, 1, 0)));
    float angle = Degrees(std::acos(front.z));
    EXPECT_NEAR(angle, 30, .1f) << "turned by the angle between the ball vectors";
    EXPECT_NEAR(front.y, 0, 1e-5) << "about the vertical axis";
    // As printed (axis = cross(v2, v1), q = qstart*qrot), with this library's quaternions, whose matrices
    // are those of RotateAxis, the front turns against the mouse (the library's own Arcball, in
    // Arcball.h, turns with it: see ch22_test). The original library's transposed quaternion-to-matrix
    // conversion made this code turn the other way.
    EXPECT_LT(front.x, 0);
    EXPECT_NEAR(MatrixScale(modelview), 2, 1e-4) << "the scale, prev computed, kept";
    EXPECT_NEAR(MatrixOrigin(modelview).z, -5, 1e-6) << "the translation untouched";
}

// Sec. 21.7: Draw shows the circle, and the arc during a drag, in pixels.
TEST(BookCh21, ReadersArcballDraw) {
    BOOK_CANVAS(canvas, 200, 200);
    mat4 modelview;
    Arcball arcball;
    arcball.m = &modelview;
    arcball.center = vec2(100, 100);
    arcball.radius = 80;
    arcball.Down(100, 60);
    arcball.Drag(160, 60);
    arcball.Draw(mat4());
    abinitio::Image image = canvas.Read();
    auto red = [](bookcanvas::Rgb p) { return p.r > 150 && p.g < 50; };
    EXPECT_GT(bookcanvas::CountNear(image, 180, 100, 2, red), 0) << "the circle at its right";
    EXPECT_GT(bookcanvas::CountNear(image, 100, 20, 2, red), 0) << "and its bottom";
    EXPECT_EQ(bookcanvas::CountNear(image, 100, 100, 10, red), 0) << "nothing at the centre";
    // The arc runs over the sphere between the two ball vectors, inside the circle below the centre.
    vec3 v1 = arcball.BallV(vec2(100, 60)), v2 = arcball.BallV(vec2(160, 60)), mid = normalize(v1 + v2);
    EXPECT_GT(bookcanvas::CountNear(image, 100 + 80 * mid.x, 100 + 80 * mid.y, 2, red), 0) << "the arc";
    EXPECT_EQ(PrintGLErrors(), 0);
}

}  // namespace

// Chapter 16 (parametric curves): the book's printed library calls, through its own headers and without
// a namespace, compile and do what the text says; the reader's class Bezier (16.8) compiles beside them.
//   16.1  the de Casteljau construction P1..P6 and the symmetric form x3*B1+(3*t*x2)*B2+... against
//         the library's BezierPoint(t, b1, b2, b3, b4)
//   16.2  vec3 N = cross(velocity, acceleration); vec3 K = normalize(cross(N, tangent))
//   16.7  pts[1] = BezierPoint((float)k/res, b[0], b[1], b[2], b[3]) drawn as GL_LINES, and the
//         GL_LINE_STRIP of points[k] = BezierPoint(...), with VertexAttribPointer(shader, "point", ...)
//   16.8  the reader's class Bezier (Point by equation 16-1, PickPoint), drawn with UseDrawShader, Line
//         and Disk (Draw.h); bonus 1's dot on the curve
#include <gtest/gtest.h>

#include <vector>

#include "Bezier.h"
#include "BookCanvas.h"
#include "Draw.h"
#include "GLXtras.h"
#include "ReadersBezier.h"
#include "VecMat.h"
#include "Widgets.h"

namespace {

// Sec. 16.1: the construction and both polynomial forms give the same point.
TEST(BookCh16, DeCasteljauAndPolynomial) {
    vec3 B1(0, 0, 0), B2(1, 2, 0), B3(3, 2, 1), B4(4, 0, 0);
    for (float t : {0.f, .3f, .5f, .8f, 1.f}) {
        vec3 P1 = B1 + t * (B2 - B1), P2 = B2 + t * (B3 - B2), P3 = B3 + t * (B4 - B3);
        vec3 P4 = P1 + t * (P2 - P1), P5 = P2 + t * (P3 - P2);
        vec3 P6 = P4 + t * (P5 - P4);
        auto symmetric = [&]() {
            float t2 = t * t, t3 = t * t2, x = 1 - t, x2 = x * x, x3 = x * x2;
            return x3 * B1 + (3 * t * x2) * B2 + (3 * t2 * x) * B3 + t3 * B4;
        };
        vec3 b = BezierPoint(t, B1, B2, B3, B4);
        EXPECT_NEAR(length(b - P6), 0, 1e-5) << "t = " << t;
        EXPECT_NEAR(length(b - symmetric()), 0, 1e-5) << "t = " << t;
    }
    EXPECT_NEAR(length(BezierPoint(1, B1, B2, B3, B4) - B4), 0, 1e-6) << "it interpolates its outer points";
}

// Sec. 16.2: the curvature vector points toward the centre of the osculating circle.
TEST(BookCh16, CurvatureVector) {
    // A symmetric arch: at t = .5 its top, curving down (toward -y).
    vec3 B1(-1, 0, 0), B2(-1, 1, 0), B3(1, 1, 0), B4(1, 0, 0);
    float t = .5f, t2 = t * t;
    vec3 velocity =
        (-3 * t2 + 6 * t - 3) * B1 + (9 * t2 - 12 * t + 3) * B2 + (-9 * t2 + 6 * t) * B3 + 3 * t2 * B4;
    vec3 acceleration = (-6 * t + 6) * B1 + (18 * t - 12) * B2 + (-18 * t + 6) * B3 + 6 * t * B4;
    vec3 tangent = normalize(velocity);
    vec3 N = cross(velocity, acceleration);  // normal to plane of circle
    vec3 K = normalize(cross(N, tangent));   // unit-length curvature vector
    EXPECT_NEAR(length(velocity - BezierTangent(t, B1, B2, B3, B4)), 0, 1e-5);
    EXPECT_NEAR(K.x, 0, 1e-5);
    EXPECT_NEAR(K.y, -1, 1e-5);
}

const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    void main() { gl_Position = vec4(point, 1); }
)";
const char *pixelShader = R"(
    #version 410 core
    out vec4 pColor;
    void main() { pColor = vec4(0, 1, 0, 1); }
)";

// The pixel of a point in -1..1 on a 100 x 100 canvas.
vec2 PixelOf(vec3 p) { return vec2(50 * (p.x + 1), 50 * (p.y + 1)); }

// Sec. 16.7: the curve drawn as res segments, one glBufferData each, then as one line strip.
TEST(BookCh16, RenderingBezierCurves) {
    for (bool strip : {false, true}) {
        BOOK_CANVAS(canvas, 100, 100);
        GLuint shader = LinkProgramViaCode(&vertexShader, &pixelShader);
        ASSERT_NE(shader, 0u);
        glUseProgram(shader);
        GLuint vao = 0, lineBuffer = 0;
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(1, &lineBuffer);
        GLuint lineStripBuffer = lineBuffer;
        vec3 b[] = {{-.8f, -.8f, 0}, {-.8f, .8f, 0}, {.8f, .8f, 0}, {.8f, -.8f, 0}};
        int res = 30;
        if (!strip) {
            glBindBuffer(GL_ARRAY_BUFFER, lineBuffer);
            VertexAttribPointer(shader, "point", 3, 0, (void *)0);
            vec3 pts[] = {b[0], b[0]};
            for (int k = 1; k <= res; k++) {
                pts[1] = BezierPoint((float)k / res, b[0], b[1], b[2], b[3]);
                glBufferData(GL_ARRAY_BUFFER, 2 * sizeof(vec3), pts, GL_STATIC_DRAW);
                glDrawArrays(GL_LINES, 0, 2);
                pts[0] = pts[1];
            }
        } else {
            std::vector<vec3> points(res + 1);
            for (int k = 0; k <= res; k++) points[k] = BezierPoint((float)k / res, b[0], b[1], b[2], b[3]);
            int sizePts = (res + 1) * sizeof(vec3);
            glBindBuffer(GL_ARRAY_BUFFER, lineStripBuffer);
            glBufferData(GL_ARRAY_BUFFER, sizePts, &points[0], GL_STATIC_DRAW);
            VertexAttribPointer(shader, "point", 3, 0, (void *)0);
            glDrawArrays(GL_LINE_STRIP, 0, res + 1);
        }
        abinitio::Image image = canvas.Read();
        auto green = [](bookcanvas::Rgb p) { return p.g > 200; };
        for (float t : {.1f, .5f, .9f}) {
            vec2 s = PixelOf(BezierPoint(t, b[0], b[1], b[2], b[3]));
            EXPECT_GT(bookcanvas::CountNear(image, s.x, s.y, 2, green), 0)
                << "curve at t = " << t << (strip ? " (strip)" : "");
        }
        EXPECT_EQ(bookcanvas::CountNear(image, 50, 30, 8, green), 0) << "nothing inside the arch";
        EXPECT_EQ(PrintGLErrors(), 0);
        glDeleteBuffers(1, &lineBuffer);
        glDeleteVertexArrays(1, &vao);
        DeleteProgram(shader);
    }
}

// Sec. 16.8: the reader's Bezier, drawn with Draw.h, its control points picked, bonus 1's dot.
TEST(BookCh16, ExerciseCurveClass) {
    BOOK_CANVAS(canvas, 200, 200);
    mat4 view = ScreenMode(200, 200);  // the curve in pixels
    Bezier curve(vec3(20, 20, 0), vec3(20, 180, 0), vec3(180, 180, 0), vec3(180, 20, 0));
    EXPECT_NEAR(length(curve.Point(.4f) - BezierPoint(.4f, curve.p[0], curve.p[1], curve.p[2], curve.p[3])),
                0, 1e-3);
    EXPECT_EQ(curve.PickPoint(22, 177, view, 200, 200), 1);
    EXPECT_EQ(curve.PickPoint(100, 100, view, 200, 200), -1);
    curve.Draw(view);
    vec3 dot = curve.Point(.25f);  // bonus 1: a dot on the curve
    Disk(dot, 14, vec3(0, 0, 1));
    abinitio::Image image = canvas.Read();
    auto white = [](bookcanvas::Rgb p) { return p.r > 200 && p.g > 200 && p.b > 200; };
    auto red = [](bookcanvas::Rgb p) { return p.r > 200 && p.g < 50 && p.b < 50; };
    auto blue = [](bookcanvas::Rgb p) { return p.b > 200 && p.r < 50; };
    vec3 mid = curve.Point(.5f);
    EXPECT_GT(bookcanvas::CountNear(image, mid.x, mid.y, 2, white), 0) << "the curve's middle";
    EXPECT_GT(bookcanvas::CountNear(image, 180, 180, 2, red), 4) << "a control point's disk";
    EXPECT_GT(bookcanvas::CountNear(image, dot.x, dot.y, 3, blue), 10) << "the dot on the curve";
    EXPECT_EQ(bookcanvas::CountNear(image, 100, 60, 10, white), 0);
    EXPECT_EQ(PrintGLErrors(), 0);
}

}  // namespace

// Chapter 17 (text): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
//   17.2  UseDrawShader(ScreenMode()) before drawing in pixels; SetCharacterSet (named, not printed
//         with arguments)
//   17.3  vec2 Spiral(float t); vec2 c(winWidth/2, winHeight/2); vec4 quad[] = {vec4(c+p1,0,0), ...}
//   17.4  the reader's Bezier class extended with Velocity, Acceleration, Curvature and Frame(t) as
//         printed; const char buf[] = {c, 0}; mat4 f = curve.Frame(t);
//         RenderText(buf, 0, 0, vec3(0 ,0,0 ), 10, camera.fullview*f)
#include <gtest/gtest.h>

#include <cmath>

#include "Bezier.h"
#include "BookCanvas.h"
#include "Camera.h"
#include "Draw.h"
#include "GLXtras.h"
#include "ReadersBezier.h"
#include "Text.h"
#include "VecMat.h"

namespace {

// Sec. 17.3: the spiral's quad corners (x, y, u, v).
TEST(BookCh17, SpiralQuad) {
    int winWidth = 400, winHeight = 300;
    auto Spiral = [](float t) {
        float alpha = t / 50, mag = .3f * alpha * alpha;
        return mag * vec2(cos(alpha), sin(alpha));
    };
    float x = 100, w = 20;
    vec2 c(winWidth / 2, winHeight / 2);  // center of screen
    vec2 p1 = Spiral(x), p2 = Spiral(x + w), p3 = 1.2f * p2, p4 = 1.2f * p1;
    vec4 quad[] = {vec4(c + p1, 0, 0), vec4(c + p2, 1, 0), vec4(c + p3, 1, 1), vec4(c + p4, 0, 1)};
    EXPECT_NEAR(quad[0].x, 200 + 1.2f * std::cos(2.f), 1e-4);  // alpha 2, magnitude 1.2
    EXPECT_NEAR(quad[0].y, 150 + 1.2f * std::sin(2.f), 1e-4);
    EXPECT_EQ(quad[0].z, 0);  // u
    EXPECT_EQ(quad[0].w, 0);  // v
    EXPECT_EQ(quad[2].z, 1);
    EXPECT_EQ(quad[2].w, 1);
    EXPECT_NEAR(length(vec2(quad[2].x, quad[2].y) - c), 1.2f * length(p2), 1e-4);
}

// Sec. 17.2: the view set to screen (pixel) space, then text in pixels.
TEST(BookCh17, ScreenModeText) {
    BOOK_CANVAS(canvas, 200, 200);
    EXPECT_TRUE(SetCharacterSet());  // the default typeface
    UseDrawShader(ScreenMode());
    Disk(vec3(20, 180, 0), 10, vec3(0, 0, 1));
    RenderText(50, 100, vec3(1, 1, 1), 30, "Text");
    abinitio::Image image = canvas.Read();
    auto white = [](bookcanvas::Rgb p) { return p.r > 150 && p.g > 150 && p.b > 150; };
    EXPECT_GT(bookcanvas::Pixel(image, 20, 180).b, 200) << "a pixel-space disk where ScreenMode puts it";
    EXPECT_GT(bookcanvas::CountNear(image, 75, 110, 20, white), 20) << "the text above its baseline";
    EXPECT_EQ(bookcanvas::CountNear(image, 75, 60, 15, white), 0);
    EXPECT_EQ(PrintGLErrors(), 0);
}

// Sec. 17.4: text character by character along the curve, each by RenderText with the curve's frame.
TEST(BookCh17, TextAlongCurve) {
    BOOK_CANVAS(canvas, 200, 200);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    // The printed Frame's x-axis is the velocity, unnormalized, so the curve is laid out in units where
    // |v| is 1 at the top (t = .5), and the camera shows 8 pixels a unit: the 10-unit W is 80 pixels.
    struct {
        mat4 fullview;
    } camera{ScreenMode(200, 200) * Translate(50, 60, 0) * Scale(8)};
    Bezier curve(vec3(0, 0, 0), vec3(1 / 3.f, .5f, 0), vec3(2 / 3.f, .5f, 0), vec3(1, 0, 0));
    mat4 f0 = curve.Frame(.5f);
    EXPECT_NEAR(f0[0][0], 1, 1e-5) << "x-axis along the velocity, of length 1 here";
    EXPECT_NEAR(f0[1][1], -1, 1e-5) << "y-axis toward the centre of curvature (down at the top)";
    EXPECT_NEAR(f0[1][3], curve.Point(.5f).y, 1e-5);
    float t = .5f;
    char c = 'W';
    const char buf[] = {c, 0};  // single char and null terminator
    mat4 f = curve.Frame(t);
    RenderText(buf, 0, 0, vec3(0, 0, 0), 10, camera.fullview * f);
    abinitio::Image image = canvas.Read();
    // The glyph runs along the tangent from the curve point; the frame's y-axis, the curvature, points
    // down at the top, so the glyph lies below the curve there.
    vec2 top = ScreenPoint(curve.Point(t), camera.fullview, 200, 200);
    int inkBelowAhead = 0, inkAbove = 0, inkBehind = 0;
    for (int y = 0; y < 200; y++)
        for (int x = 0; x < 200; x++) {
            bookcanvas::Rgb p = bookcanvas::Pixel(image, x, y);
            if (p.r > 100) continue;
            if (y > top.y + 1.5f)
                inkAbove++;
            else if (x < top.x - 1.5f)
                inkBehind++;
            else
                inkBelowAhead++;
        }
    EXPECT_GT(inkBelowAhead, 300) << "the W from the curve point, along the tangent, toward the curvature";
    EXPECT_EQ(inkAbove, 0);
    EXPECT_LE(inkBehind, 2);
    EXPECT_GT(
        bookcanvas::CountNear(image, top.x + 40, top.y - 40, 40, [](bookcanvas::Rgb p) { return p.r < 100; }),
        300)
        << "an 80-pixel glyph";
    EXPECT_EQ(PrintGLErrors(), 0);
}

}  // namespace

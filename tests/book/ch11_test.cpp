// Chapter 11 (widgets): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says — with GLFW cursor positions (window coordinates,
// y down) as the book's callbacks pass them, at a content scale of 1 and of 2 (the window's sizes
// injected with abinitio::book::SetWindowSizesOverride, as no window is open here).
// Sections: 11.4 Magnifier (Magnifier mag(...), Magnifier::Display(loc)), 11.5 Lights! Action!
// (lightSource, hLight, SetUniform lightPos, UseDrawShader, Disk, Mover mover, void *picked,
// MouseOver(x, y, lightSource, camera.fullview), lightMover.Down(picked, ...), mover.Drag,
// camera.MouseDown/MouseDrag), 11.5 bonus (::MouseOver with xCursorOffset, yCursorOffset,
// mover.Down(&(*l).p, ...), xlights and SetUniform3v).
#include <gtest/gtest.h>

#include <vector>

#include "BookGL.h"
#include "Camera.h"
#include "Draw.h"
#include "GLXtras.h"
#include "Magnifier.h"
#include "VecMat.h"
#include "Widgets.h"
#include "glfw3.h"

namespace {

// The window: 200 x 200 cursor units; the framebuffer: 200*scale pixels square.
struct Window {
    explicit Window(int scale) : size(200 * scale) {
        abinitio::book::WindowSizes sizes{200, 200, size, size};
        abinitio::book::SetWindowSizesOverride(&sizes);
    }
    ~Window() { abinitio::book::SetWindowSizesOverride(nullptr); }
    // Where a framebuffer pixel (y up) is under the cursor (y down).
    vec2 Cursor(vec2 pixel) const { return vec2(pixel.x * 200 / size, (size - pixel.y) * 200 / size); }
    int size;
};

// Sec. 11.5, as printed, in a test fixture (the book's globals as members; x, y are the cursor
// position its callbacks get from GLFW; GLFW_PRES mended to GLFW_PRESS; the book also calls the
// mover lightMover: a reference bridges the two names).
class BookCh11 : public ::testing::TestWithParam<int> {
protected:
    vec3 lightSource = vec3(1.7f, 1.1f, 1.3f);
    Camera camera = Camera(200, 200, vec3(0, 0, 0), vec3(0, 0, -12));  // sized as the window
    Mover mover;                                                       // to reposition light source
    void *picked = NULL;                                               // camera or light selected?
    Mover &lightMover = mover;

    void MouseButton(double x, double y, int action) {
        picked = NULL;
        if (action == GLFW_PRESS) {
            if (MouseOver(x, y, lightSource, camera.fullview)) {
                //  MouseOver is in Widget.h
                picked = &lightSource;
                lightMover.Down(picked, x, y, camera.modelview, camera.persp);
            } else {
                picked = &camera;
                camera.MouseDown(x, y);
            }
        }
    }
    void MouseMove(double x, double y) {
        if (picked == &lightSource) mover.Drag(x, y, camera.modelview, camera.persp);
        if (picked == &camera) camera.MouseDrag(x, y);
    }
    // The light's projection in framebuffer pixels (y up).
    vec2 LightPixel(int size) const { return ScreenPoint(lightSource, camera.fullview, size, size); }
};

INSTANTIATE_TEST_SUITE_P(ContentScale, BookCh11, ::testing::Values(1, 2));

// MouseOver is true at the light's projection and false 20 cursor units away, at either scale.
TEST_P(BookCh11, MouseOverTheLight) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    Window window(GetParam());
    booktest::Target target(window.size, window.size);  // the viewport the book's form reads
    vec2 c = window.Cursor(LightPixel(window.size));
    EXPECT_TRUE(MouseOver(double(c.x), double(c.y), lightSource, camera.fullview));
    EXPECT_TRUE(MouseOver(double(c.x + 8), double(c.y - 6), lightSource, camera.fullview))
        << "10 cursor units away: within the 12 of the book";
    EXPECT_FALSE(MouseOver(double(c.x + 20), double(c.y), lightSource, camera.fullview));
    EXPECT_FALSE(MouseOver(double(c.x), double(c.y + 20), lightSource, camera.fullview)) << "y is down";
    if (GetParam() == 2) {
        EXPECT_GT(length(LightPixel(window.size) - c), 50)
            << "cursor and pixel differ: a real test of the map";
    }
}

// Clicking the light picks it, and dragging moves it under the cursor; clicking elsewhere turns the
// camera instead.
TEST_P(BookCh11, DragTheLightOrTheCamera) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    Window window(GetParam());
    booktest::Target target(window.size, window.size);
    vec2 c = window.Cursor(LightPixel(window.size));
    MouseButton(c.x, c.y, GLFW_PRESS);
    ASSERT_EQ(picked, &lightSource);
    vec3 before = lightSource;
    vec4 eyeBefore = camera.modelview * vec4(before, 1);
    MouseMove(c.x - 30, c.y + 10);  // 30 left and 10 down the window
    vec2 moved = window.Cursor(LightPixel(window.size));
    EXPECT_NEAR(moved.x, c.x - 30, .05f);
    EXPECT_NEAR(moved.y, c.y + 10, .05f);
    vec4 eyeAfter = camera.modelview * vec4(lightSource, 1);
    EXPECT_NEAR(eyeAfter.z, eyeBefore.z, 1e-4f) << "in the plane perpendicular to the view";
    // Away from the light: the camera.
    mat4 view = camera.modelview;
    MouseButton(20, 100, GLFW_PRESS);
    ASSERT_EQ(picked, &camera);
    MouseMove(60, 100);
    camera.MouseUp();
    EXPECT_NE(camera.modelview, view) << "the drag turned the camera";
    EXPECT_LT(vec3(camera.modelview * vec4(1, 0, 0, 0)).z, -.05f)
        << "dragging the ball's left rim right turns +x away from the viewer";
}

// Sec. 11.5's Display: the light sent in eye space, and a red disk drawn where it projects.
TEST_P(BookCh11, DisplayTheLight) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    Window window(GetParam());
    booktest::Target target(window.size, window.size);
    const char *vertexShader =
        "#version 150\nin vec3 point;\nvoid main() { gl_Position = vec4(point, 1); }\n";
    const char *pixelShader =
        "#version 150\nuniform vec3 lightPos;\nout vec4 pColor;\nvoid main() { pColor = vec4(lightPos, 1); "
        "}\n";
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    glUseProgram(program);
    vec4 hLight = camera.modelview * vec4(lightSource, 1);
    vec3 light(hLight.x, hLight.y, hLight.z);
    SetUniform(program, "lightPos", light);
    float sent[3];
    glGetUniformfv(program, UniformLocation(program, "lightPos"), sent);
    EXPECT_NEAR(sent[2], 1.3f - 12, 1e-4f) << "eye space: moved 12 away";
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    UseDrawShader(camera.fullview);
    Disk(lightSource, 12, vec3(1, 0, 0));
    vec2 p = LightPixel(window.size);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(int(p.x), int(p.y)), 255, 0, 0))
        << booktest::Pixel(int(p.x), int(p.y));
    EXPECT_TRUE(booktest::Near(booktest::Pixel(int(p.x) + 20, int(p.y)), 0, 0, 0));
    EXPECT_EQ(PrintGLErrors(), 0);
    DeleteProgram(program);
}

// Sec. 11.5 bonus: the cursor offsets (added to x, y) and a Mover per light.
struct Light {
    vec3 p;
};

TEST_P(BookCh11, BonusMultipleLightsWithCursorOffsets) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    Window window(GetParam());
    booktest::Target target(window.size, window.size);
    std::vector<Light> lights = {{vec3(-1, -1, 0)}, {vec3(1, 1, 0)}};
    mat4 fullview = camera.fullview, modelview = camera.modelview, persp = camera.persp;
    vec2 tip = window.Cursor(ScreenPoint(lights[1].p, fullview, window.size, window.size));
    double x = tip.x + 15, y = tip.y;  // the cursor's hot spot 15 right of the arrow's drawn tip
    int xCursorOffset = -15, yCursorOffset = 0;
    EXPECT_FALSE(::MouseOver(x, y, lights[1].p, fullview)) << "15 units off without the offsets";
    for (size_t i = 0; i < lights.size(); i++)
        if (::MouseOver(x, y, lights[i].p, fullview, xCursorOffset, yCursorOffset)) {
            picked = &lights[i];
            Light *l = &lights[i];  // the book's l, undeclared in the excerpt
            mover.Down(&(*l).p, x, y, modelview, persp);
        }
    ASSERT_EQ(picked, &lights[1]);
    vec3 before = lights[1].p;
    mover.Drag(x + 5, y, modelview, persp);
    vec3 pDif = mover.Drag(x + 10, y, modelview, persp);
    EXPECT_GT(lights[1].p.x, before.x) << "dragged right";
    EXPECT_NEAR(length(pDif - (lights[1].p - before)), 0, 1e-5f) << "the change from mouse-down (sec. 22.2)";
    EXPECT_NEAR(lights[1].p.y, before.y, 1e-3f);
    // Display: the lights in eye space and their colours, as arrays.
    const char *vertexShader =
        "#version 150\nin vec3 point;\nvoid main() { gl_Position = vec4(point, 1); }\n";
    const char *pixelShader = R"(
        #version 150
        uniform int nlights;
        uniform vec3 lights[20];
        uniform vec3 lightColors[20];
        out vec4 pColor;
        void main() { pColor = vec4(lights[nlights-1]+lightColors[nlights-1], 1); }
    )";
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    glUseProgram(program);
    int nlights = 2;
    vec3 lightPoints[] = {lights[0].p, lights[1].p}, lightColors[] = {vec3(1, 0, 0), vec3(0, 1, 0)};
    {
        vec3 *lights = lightPoints;  // the excerpt's lights[i] is a point here
        vec3 xlights[4];
        for (int i = 0; i < nlights; i++) {
            vec4 xl(camera.modelview * vec4(lights[i], 1));
            xlights[i] = vec3(xl.x, xl.y, xl.z);
        }
        SetUniform(program, "nlights", nlights);
        SetUniform3v(program, "lights", nlights, &xlights[0].x);
        SetUniform3v(program, "lightColors", nlights, &lightColors[0].x);
        float got[3];
        glGetUniformfv(program, UniformLocation(program, "lights[1]"), got);
        EXPECT_NEAR(got[2], xlights[1].z, 1e-5f);
        glGetUniformfv(program, UniformLocation(program, "lightColors[1]"), got);
        EXPECT_EQ(got[1], 1);
    }
    EXPECT_EQ(PrintGLErrors(), 0);
    DeleteProgram(program);
}

// The book's forms read the viewport: in 7.6's right-half viewport the light is found there.
TEST_P(BookCh11, MouseOverInTheRightHalf) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    Window window(GetParam());
    booktest::Target target(window.size, window.size);
    int half = window.size / 2;
    glViewport(half, 0, half, window.size);
    Camera camera(100, 200, vec3(0, 0, 0), vec3(0, 0, -12));  // the right half, in window units
    vec2 p = ScreenPoint(lightSource, camera.fullview, half, window.size) + vec2(float(half), 0);
    vec2 c = window.Cursor(p);
    EXPECT_TRUE(MouseOver(double(c.x), double(c.y), lightSource, camera.fullview));
    EXPECT_FALSE(MouseOver(double(c.x) - 100, double(c.y), lightSource, camera.fullview)) << "left half";
    glViewport(0, 0, window.size, window.size);
}

// Sec. 11.4: the magnifier shows the source window's pixels enlarged at loc.
TEST(BookCh11Magnifier, DisplayAtLoc) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    booktest::Target target(200, 200);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(40, 40, 20, 20);  // a yellow square around (50, 50)
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    int xSource = 50, ySource = 50, xDispSize = 60, yDispSize = 60, pSize = 10;
    Magnifier mag(xSource, ySource, xDispSize, yDispSize, pSize);  // 6 x 6 source pixels
    int2 loc(120, 120);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(150, 150), 0, 0, 255));
    mag.Display(loc);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(150, 150), 255, 255, 0)) << booktest::Pixel(150, 150);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(100, 100), 0, 0, 255)) << "outside the display";
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], 200) << "the viewport is left as it was";
    EXPECT_EQ(PrintGLErrors(), 0);
    mag.Release();
}

}  // namespace

namespace {

// The map under the book's forms: a 200 x 100 window over a 400 x 200 framebuffer (scale 2).
TEST(BookCh11Mapping, CursorToFramebufferAtContentScale2) {
    abinitio::book::WindowSizes sizes{200, 100, 400, 200};
    vec2 p = abinitio::book::CursorToFramebuffer(50, 25, sizes);
    EXPECT_EQ(p, vec2(100, 150)) << "x doubled; y from the top (25) becomes 200 - 50 from the bottom";
    EXPECT_EQ(abinitio::book::CursorToFramebuffer(0, 0, sizes), vec2(0, 200)) << "upper-left corner";
    EXPECT_EQ(abinitio::book::ContentScale(sizes), 2);
}

}  // namespace

// Chapter 7 (perspective): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
// Sections: 7.5 "Viewport Transformation" (Resize: Perspective), 7.6 Cube in Perspective (the cube,
// tranNew and the dolly, Perspective, the modelview chain, SetUniform of view, VertexAttribPointer
// of 3-D points, left and right viewports; GL_QUADS, so a compatibility context).
#include <gtest/gtest.h>

#include <cmath>

#include "BookGL.h"
#include "GLXtras.h"
#include "VecMat.h"
#include "glfw3.h"

namespace {

float fieldOfView = 30, cubeSize = .05f, cubeStretch = cubeSize;
float aspectRatio = 1, nearDst = .001f, farDst = 500;
mat4 persp;

// Sec. 7.5, as printed.
void Resize(GLFWwindow *w, int width, int height) {
    // recompute perspective matrix and reset viewport
    persp = Perspective(fieldOfView, aspectRatio, nearDst, farDst);
    glViewport(0, 0, width, height);
}

// Sec. 7.5: the perspective matrix sends the near and far planes to -1 and +1 (after the divide)
// and scales x by the aspect ratio.
TEST(BookCh07, PerspectiveMapsTheFrustum) {
    aspectRatio = 2;
    persp = Perspective(fieldOfView, aspectRatio, nearDst, farDst);
    vec4 n = persp * vec4(0, 0, -nearDst, 1), f = persp * vec4(0, 0, -farDst, 1);
    EXPECT_NEAR(n.z / n.w, -1, 1e-4f);
    EXPECT_NEAR(f.z / f.w, 1, 1e-4f);
    float top = std::tan(Radians(fieldOfView / 2));  // at distance 1, the top of the view
    vec4 t = persp * vec4(0, top, -1, 1), r = persp * vec4(top * aspectRatio, 0, -1, 1);
    EXPECT_NEAR(t.y / t.w, 1, 1e-4f);
    EXPECT_NEAR(r.x / r.w, 1, 1e-4f);
}

// Sec. 7.6, as printed.
float l = -1, r = 1, b = -1, t = 1, n = -1, f = 1;  // left, right, bottom, top, near, far
float points[][3] = {{l, b, n}, {l, b, f}, {l, t, n}, {l, t, f}, {r, b, n}, {r, b, f}, {r, t, n}, {r, t, f}};
float colors[][3] = {{0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, 0, 0}, {1, 1, 1}};
int faces[][4] = {{1, 3, 2, 0}, {6, 7, 5, 4}, {4, 5, 1, 0}, {3, 7, 6, 2}, {2, 6, 4, 0}, {5, 7, 3, 1}};

const char *vertexShader = R"(
    #version 130
    in vec3 point;
    in vec3 color;
    out vec4 vColor;
    uniform mat4 view;
    void main() {
        gl_Position = view*vec4(point, 1);
        vColor = vec4(color, 1);
    }
)";
const char *pixelShader =
    "#version 130\nin vec4 vColor;\nout vec4 pColor;\nvoid main() { pColor = vColor; }\n";

// Sec. 7.6: the cube, shaded on the left and outlined on the right; the cube's near face (z = 1
// faces the viewer, red/yellow/white/...) is what the left half shows at its centre.
TEST(BookCh07, CubeInPerspectiveLeftAndRight) {
    BOOK_GL_OR_SKIP(booktest::Profile::Compatibility);
    booktest::Target target(200, 100);
    ASSERT_TRUE(target.Complete());
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    GLuint vBuffer = 0;
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(points) + sizeof(colors), NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(points), points);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof(points), sizeof(colors), colors);
    vec2 rotNew(0, 0);
    vec3 tranOld, tranNew(0, 0, -1);  // old/new translate
    float spin = -1;
    tranNew.z += spin > 0 ? -.1f : .1f;  // dolly in/out
    EXPECT_NEAR(tranNew.z, -.9f, 1e-6f);
    EXPECT_EQ(tranOld, vec3(0, 0, 0)) << "a vec3 starts at zero";
    glClearColor(.5f, .5f, .5f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(program);
    VertexAttribPointer(program, "point", 3, 0, (void *)0);
    VertexAttribPointer(program, "color", 3, 0, (void *)sizeof(points));
    int screenWidth = target.width, screenHeight = target.height;
    int halfWidth = screenWidth / 2;
    float aspectRatio = (float)halfWidth / (float)screenHeight;
    float nearDist = .001f, farDist = 500;  // distance on -z axis
    mat4 persp = Perspective(fieldOfView, aspectRatio, nearDist, farDist);
    mat4 scale = Scale(cubeSize, cubeSize, cubeStretch);  // unit cube too big, z stretch
    mat4 rot = RotateY(rotNew.x) * RotateX(rotNew.y);     // mouse-specified
    mat4 tran = Translate(tranNew);                       // mouse-specified
    mat4 modelview = tran * rot * scale;                  // all affine transformations
    mat4 view = persp * modelview;                        // one matrix for all xforms
    SetUniform(program, "view", view);                    // send to shader
    vec4 c = view * vec4(0, 0, 0, 1);
    EXPECT_NEAR(c.x / c.w, 0, 1e-5);  // the cube's centre projects to the middle of the viewport
    EXPECT_NEAR(c.y / c.w, 0, 1e-5);
    glViewport(0, 0, halfWidth, screenHeight);  // left half of app: solid cube
    glDrawElements(GL_QUADS, sizeof(faces) / sizeof(int), GL_UNSIGNED_INT, faces);
    glViewport(halfWidth, 0, halfWidth, screenHeight);  // right half: line-drawn cube
    glLineWidth(1);              // the book's 5: wide lines are optional in GL 3+, and the test needs none
    for (int i = 0; i < 6; i++)  // draw outline each face
        glDrawElements(GL_LINE_LOOP, 4, GL_UNSIGNED_INT, &faces[i]);
    EXPECT_EQ(PrintGLErrors(), 0);
    // The near face (z = +1: colours red, magenta... interpolated) covers the left half's centre.
    booktest::Rgba centre = booktest::Pixel(50, 50), outside = booktest::Pixel(5, 5);
    EXPECT_FALSE(booktest::Near(centre, 128, 128, 128)) << "shaded cube at the centre: " << centre;
    EXPECT_TRUE(booktest::Near(outside, 128, 128, 128)) << outside;
    EXPECT_TRUE(booktest::Near(booktest::Pixel(150, 50), 128, 128, 128)) << "outlined: the middle is empty";
    glViewport(0, 0, screenWidth, screenHeight);
    glDisable(GL_DEPTH_TEST);
    glDeleteBuffers(1, &vBuffer);
    DeleteProgram(program);
}

// Sec. 7.5's Resize callback: the perspective for the aspect ratio and a full-window viewport.
TEST(BookCh07, ResizeCallback) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    aspectRatio = 1.5f;
    Resize(nullptr, 300, 200);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], 300);
    EXPECT_EQ(vp[3], 200);
    EXPECT_NEAR(persp[1][1] / persp[0][0], 1.5f, 1e-5f);
}

}  // namespace

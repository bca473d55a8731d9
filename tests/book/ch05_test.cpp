// Chapter 5 (geometric transformations): the book's printed library calls, through its own headers
// and without a namespace, compile and do what the text says.
// Sections: 5.3 "Event Loop Animation" (SetUniform of radAng from elapsed time, VertexAttribPointer).
#include <gtest/gtest.h>
#include <time.h>

#include "BookGL.h"
#include "GLXtras.h"
#include "VecMat.h"

namespace {

const char *vertexShader = R"(
    #version 150
    in vec2 point;
    in vec3 color;
    out vec4 vColor;
    uniform float radAng = 0;  // rotation in radians
    vec2 Rotate2D(vec2 v) {
        float c = cos(radAng), s = sin(radAng);
        return vec2(c*v.x-s*v.y, s*v.x+c*v.y);  // return v rotated about origin by radAng
    }
    void main() {
        vec2 r = Rotate2D(point);
        gl_Position = vec4(r, 0, 1);  // 2D r is promoted to 4D! (explained later)
        vColor = vec4(color, 1);
    }
)";

const char *pixelShader = R"(
    #version 150
    in vec4 vColor;
    out vec4 pColor;
    void main() { pColor = vColor; }
)";

GLuint program = 0;
vec2 points[] = {{.5f, -.1f}, {.9f, 0}, {.5f, .1f}};  // a sliver on the +x axis
vec3 colors[] = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
int triangles[][3] = {{0, 1, 2}};

// Sec. 5.3, as printed (the missing ';' after the dt line mended); drawn with the compatibility
// profile's client-side index array, as the book does.
time_t startTime = clock();
static float degPerSec = 30;

void Display() {
    glUseProgram(program);
    // compute elapsed time, determine radAng, send to GPU
    float dt = (float)(clock() - startTime) / CLOCKS_PER_SEC;
    SetUniform(program, "radAng", (3.1415f / 180.f) * dt * degPerSec);
    glClearColor(.5, .5, .5, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    // set vertex feed for points and colors, then draw
    VertexAttribPointer(program, "point", 2, 0, (void *)0);
    VertexAttribPointer(program, "color", 3, 0, (void *)sizeof(points));
    int nvertices = sizeof(triangles) / sizeof(int);
    glDrawElements(GL_TRIANGLES, nvertices, GL_UNSIGNED_INT, triangles);
    glFlush();
}

// Sec. 5.3: three seconds in at 30 degrees a second, the sliver on +x has turned 90 degrees, to +y.
TEST(BookCh05, RotatingLetterAngleFromElapsedTime) {
    BOOK_GL_OR_SKIP(booktest::Profile::Compatibility);
    booktest::Target target(100, 100);
    ASSERT_TRUE(target.Complete());
    program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    GLuint vBuffer = 0;
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(points) + sizeof(colors), NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(points), points);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof(points), sizeof(colors), colors);
    startTime = clock() - 3 * CLOCKS_PER_SEC;
    Display();
    EXPECT_EQ(PrintGLErrors(), 0);
    float radAng = -1;
    glGetUniformfv(program, UniformLocation(program, "radAng"), &radAng);
    EXPECT_NEAR(radAng, 3.1415f / 2, .05f) << "about 90 degrees (plus the CPU time since)";
    EXPECT_TRUE(booktest::Near(booktest::Pixel(50, 85), 255, 0, 0)) << "turned to +y";
    EXPECT_TRUE(booktest::Near(booktest::Pixel(85, 50), 128, 128, 128)) << "no longer on +x";
    glDeleteBuffers(1, &vBuffer);
    DeleteProgram(program);
}

}  // namespace

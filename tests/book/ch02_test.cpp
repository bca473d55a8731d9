// Chapter 2 (the graphics pipeline): the book's printed library calls, through its own headers and
// without a namespace, compile and do what the text says.
// Sections: 2.3 ClearScreen v2 (LinkProgramViaCode, VertexAttribPointer, PrintGLErrors; #version 130
// shaders and GL_QUADS, so a compatibility context), 2.3 "Quads vs. Triangles" (six vertices).
#include <gtest/gtest.h>

#include "BookGL.h"
#include "GLXtras.h"

namespace {

// Sec. 2.3, as printed (raw strings mended: the OCR split R"( and )").
GLuint vBuffer = 0;  // GPU buf ID, valid if > 0
GLuint program = 0;  // shader ID, valid if > 0

const char *vertexShader = R"(
    #version 130
    in vec2 point;                           // 2D pt from GPU memory
    void main() {
        // REQUIREMENT 1A) transform vertex:
        gl_Position = vec4(point, 0, 1);     // 'built-in' output var
    }
)";

const char *pixelShader = R"(
    #version 130
    out vec4 pColor;
    void main() {
        // REQUIREMENT 1B) shade pixel:
        pColor = vec4(0, 1, 0, 1);           // r, g, b, alpha
    }
)";

void InitVertexBuffer() {
    // REQUIREMENT 3A) create GPU buffer, copy 4 vertices
    float pts[][2] = {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}};  // square 'object'
    glGenBuffers(1, &vBuffer);                              // ID for GPU buffer
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);                 // make it active
    glBufferData(GL_ARRAY_BUFFER, sizeof(pts), pts, GL_STATIC_DRAW);
}

void Display() {
    glUseProgram(program);                   // set local shader
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);  // activate vertex buffer
    // REQUIREMENT 3B) set vertex feeder
    VertexAttribPointer(program, "point", 2, 0, (void *)0);
    glDrawArrays(GL_QUADS, 0, 4);  // draw entire window
    glFlush();                     // complete all GL ops
}

// Sec. 2.3: "every pixel being set by the pixel shader": the whole window is green.
TEST(BookCh02, ClearScreenV2FillsTheWindowGreen) {
    BOOK_GL_OR_SKIP(booktest::Profile::Compatibility);
    booktest::Target target(64, 64);
    ASSERT_TRUE(target.Complete());
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    // REQUIREMENT 2) build shader program
    ASSERT_TRUE(program = LinkProgramViaCode(&vertexShader, &pixelShader));
    InitVertexBuffer();
    Display();
    EXPECT_EQ(PrintGLErrors(), 0);  // runtime GL error test
    for (int xy : {0, 31, 63}) EXPECT_TRUE(booktest::Near(booktest::Pixel(xy, xy), 0, 255, 0)) << xy;
    EXPECT_TRUE(booktest::Near(booktest::Pixel(0, 63), 0, 255, 0));
    glDeleteBuffers(1, &vBuffer);
    DeleteProgram(program);
}

// Sec. 2.3 "Quads vs. Triangles": without GL_QUADS, six vertices as two triangles fill it too
// (a core context here, which GL_QUADS is not part of; it needs a vertex array object and GLSL 1.50).
TEST(BookCh02, TwoTrianglesInsteadOfAQuad) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    booktest::Target target(64, 64);
    ASSERT_TRUE(target.Complete());
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const char *vertexShader150 =
        "#version 150\nin vec2 point;\nvoid main() { gl_Position = vec4(point, 0, 1); }\n";
    const char *pixelShader150 =
        "#version 150\nout vec4 pColor;\nvoid main() { pColor = vec4(0, 1, 0, 1); }\n";
    GLuint program = LinkProgramViaCode(&vertexShader150, &pixelShader150);
    ASSERT_NE(program, 0u);
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);  // core profile: the book's code plus a VAO
    glBindVertexArray(vao);
    float pts[][2] = {{-1, -1}, {-1, 1}, {1, 1}, {-1, -1}, {1, 1}, {1, -1}};
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(pts), pts, GL_STATIC_DRAW);
    glUseProgram(program);
    VertexAttribPointer(program, "point", 2, 0, (void *)0);
    glDrawArrays(GL_TRIANGLES, 0, 6);  // draw entire window
    EXPECT_EQ(PrintGLErrors(), 0);
    for (int xy : {0, 20, 45, 63}) EXPECT_TRUE(booktest::Near(booktest::Pixel(xy, 63 - xy), 0, 255, 0)) << xy;
    glDeleteBuffers(1, &buffer);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

}  // namespace

// Chapter 4 (triangles): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
// Sections: 4.3 ColorfulTriangle (vec2[]/vec3[] arrays, LinkProgramViaCode, VertexAttribPointer,
// PrintGLErrors), 4.5 interleaved vertices (struct Vertex, VertexAttribPointer with a stride and
// sizeof(vec2) offset), 4.5 glDrawElements of the triangles array.
#include <gtest/gtest.h>

#include "BookGL.h"
#include "GLXtras.h"

namespace {

// Sec. 4.3, as printed.
GLuint vBuffer = 0;
GLuint program = 0;

// a triangle (3 2D locations, 3 RGB colors)
vec2 points[] = {{-.45f, -.45f}, {.1f, .45f}, {.75f, 0}};
vec3 colors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // change #1

const char *vertexShader = R"(
    #version 150
    in vec2 point;
    in vec3 color;                             // change #2
    out vec4 vColor;
    void main() {
        gl_Position = vec4(point, 0, 1);
        vColor = vec4(color, 1);
    }
)";

const char *pixelShader = R"(
    #version 150
    in vec4 vColor;
    out vec4 pColor;                                // change #3
    void main() {
        pColor = vColor;                           // change #4
    }
)";

void InitVertexBuffer() {
    // make GPU buffer for points & colors, set it active buffer
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    // allocate buffer memory to hold points and colors
    int sPnts = sizeof(points), sCols = sizeof(colors);
    glBufferData(GL_ARRAY_BUFFER, sPnts + sCols, NULL, GL_STATIC_DRAW);
    // load data to the GPU
    glBufferSubData(GL_ARRAY_BUFFER, 0, sPnts, points);
    // start at start of buffer, for length of points array
    glBufferSubData(GL_ARRAY_BUFFER, sPnts, sCols, colors);
    // start at end of points array, for length of colors
}

void Display() {
    glClearColor(1, 1, 1, 1);      //  clear screen
    glClear(GL_COLOR_BUFFER_BIT);  //  change #5
    // access GPU vertex buffer
    glUseProgram(program);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    // connect vertex buffer to position input of vertex shader
    VertexAttribPointer(program, "point", 2, 0, (void *)0);
    // connect color in vertex buffer to input vertex buffer
    VertexAttribPointer(program, "color", 3, 0, (void *)sizeof(points));
    // render three vertices as a triangle
    glDrawArrays(GL_TRIANGLES, 0, 3);  //  change #6
    glFlush();
}

// The pixel of a window of the given size where NDC point p lands.
booktest::Rgba At(vec2 p, int size) {
    return booktest::Pixel(int((p.x + 1) * .5f * size), int((p.y + 1) * .5f * size));
}

// Sec. 4.3: a triangle, red, green and blue at its corners, blended inside, on white.
TEST(BookCh04, ColorfulTriangle) {
    BOOK_GL_OR_SKIP(booktest::Profile::Core);
    booktest::Target target(100, 100);
    ASSERT_TRUE(target.Complete());
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);  // core profile: the book's code plus a VAO
    glBindVertexArray(vao);
    program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    EXPECT_EQ(PrintGLErrors(), 0);
    InitVertexBuffer();
    Display();
    EXPECT_EQ(PrintGLErrors(), 0);
    EXPECT_TRUE(booktest::Near(booktest::Pixel(2, 98), 255, 255, 255)) << "white outside";
    vec2 nearRed = points[0] * .9f + points[2] * .05f + points[1] * .05f;
    booktest::Rgba r = At(nearRed, 100), centre = At((points[0] + points[1] + points[2]) / 3, 100);
    EXPECT_GT(r.r, 200) << r;
    EXPECT_LT(r.g, 60) << r;
    EXPECT_TRUE(booktest::Near(centre, 85, 85, 85, 12)) << "equal thirds mid-triangle: " << centre;
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &vBuffer);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

// Sec. 4.5 "Contiguous vs. Interleaved": the book's struct (the constructor the reader adds to
// make Vertex(x, y, r, g, b) work) and the two calls with stride sizeof(Vertex).
struct Vertex {
    vec2 point;
    vec3 color;
    Vertex(float x, float y, float r, float g, float b) : point(x, y), color(r, g, b) {}
};

TEST(BookCh04, InterleavedAttributes) {
    BOOK_GL_OR_SKIP(booktest::Profile::Compatibility);
    booktest::Target target(100, 100);
    ASSERT_TRUE(target.Complete());
    Vertex vertices[] = {Vertex(-.15f, .125f, 1, 1, 1),  Vertex(-.5f, -.75f, 1, 0, 0),
                         Vertex(-.5f, .75f, .5f, 0, 0),  Vertex(.17f, .75f, 1, 1, 0),
                         Vertex(.38f, .575f, .5f, 1, 0), Vertex(.38f, .35f, 0, 1, 0),
                         Vertex(.23f, .125f, 0, 1, 1),   Vertex(.5f, -.125f, 0, 0, 1),
                         Vertex(.5f, -.5f, 1, 0, 1),     Vertex(.25f, -.75f, .5f, 0, .5f)};
    int triangles[][3] = {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 5, 4}, {0, 6, 5},
                          {0, 7, 6}, {0, 8, 7}, {0, 9, 8}, {0, 1, 9}};
    EXPECT_EQ(sizeof(Vertex), 5 * sizeof(float)) << "vec2 and vec3 are plain floats, so the GPU stride fits";
    program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(vertices), vertices, GL_STATIC_DRAW);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program);
    VertexAttribPointer(program, "point", 2, sizeof(Vertex), (void *)0);
    VertexAttribPointer(program, "color", 3, sizeof(Vertex), (void *)sizeof(vec2));
    // shader    name   dim      stride           offset
    int nVertices = sizeof(triangles) / sizeof(int);
    glDrawElements(GL_TRIANGLES, nVertices, GL_UNSIGNED_INT, triangles);
    EXPECT_EQ(PrintGLErrors(), 0);
    // Vertex 0 is white; the letter's lower-left corner (vertex 1) is red.
    EXPECT_TRUE(booktest::Near(booktest::Pixel(43, 56), 255, 255, 255, 24)) << booktest::Pixel(43, 56);
    booktest::Rgba nearVertex1 = booktest::Pixel(27, 15);
    EXPECT_GT(nearVertex1.r, 180) << nearVertex1;
    EXPECT_LT(nearVertex1.b, 80) << nearVertex1;
    EXPECT_TRUE(booktest::Near(booktest::Pixel(95, 95), 0, 0, 0)) << "outside the letter";
    glDeleteBuffers(1, &vBuffer);
    DeleteProgram(program);
}

}  // namespace

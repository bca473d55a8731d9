// Chapter 19 (tessellation): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
//   19.5  SetUniform(shader, "uvScale", uvScale); SetUniform(shader, "uvOffset", uvScale*vec2(i, j))
//         for nQuadsOnEdge x nQuadsOnEdge sub-quads of one patch, each glDrawArrays(GL_PATCHES, 0, 4),
//         at levels set by glPatchParameterfv (no tessellation control shader)
#include <gtest/gtest.h>

#include "BookCanvas.h"
#include "GLXtras.h"
#include "VecMat.h"

namespace {

const char *vShader = R"(
    #version 410 core
    void main() {
        gl_Position = vec4(0);
    }
)";
const char *teShader = R"(
    #version 410 core
    layout (quads, equal_spacing, ccw) in;
    uniform vec2 uvOffset = vec2(0, 0);
    uniform float uvScale = 1;
    out vec2 teUv;
    void main() {
        teUv = uvOffset+uvScale*gl_TessCoord.st;
        gl_Position = vec4(-1+2*teUv, 0, 1);  // the quad spans the screen
    }
)";
const char *pShader = R"(
    #version 410 core
    in vec2 teUv;
    out vec4 pColor;
    void main() { pColor = vec4(teUv, 0, 1); }
)";

// Sec. 19.5: the quad as 2 x 2 sub-quads, each placed by its uv offset.
TEST(BookCh19, SubQuadsByUvOffset) {
    BOOK_CANVAS(canvas, 64, 64);
    GLuint shader = LinkProgramViaCode(&vShader, nullptr, &teShader, nullptr, &pShader);
    ASSERT_NE(shader, 0u);
    glUseProgram(shader);
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    float r = 8;
    float outerLevels[] = {r, r, r, r}, innerLevels[] = {r, r};  // floats, but use is integer
    glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, outerLevels);
    glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, innerLevels);
    glPatchParameteri(GL_PATCH_VERTICES, 4);  // patch is four-sided

    int nQuadsOnEdge = 2;  // 4 sub-quads
    float uvScale = 1.f / nQuadsOnEdge;
    EXPECT_TRUE(SetUniform(shader, "uvScale", uvScale));
    for (int i = 0; i < nQuadsOnEdge; i++)
        for (int j = 0; j < nQuadsOnEdge; j++) {
            EXPECT_TRUE(SetUniform(shader, "uvOffset", uvScale * vec2(i, j)));
            glDrawArrays(GL_PATCHES, 0, 4);
        }
    abinitio::Image image = canvas.Read();
    // Each quarter of the screen shows its own uvs: all four sub-quads were drawn where their offsets say.
    for (vec2 uv : {vec2(.25f, .25f), vec2(.75f, .25f), vec2(.25f, .75f), vec2(.75f, .75f)}) {
        bookcanvas::Rgb p = bookcanvas::Pixel(image, int(64 * uv.x), int(64 * uv.y));
        EXPECT_NEAR(p.r, 255 * uv.x, 6) << "at uv " << uv.x << ", " << uv.y;
        EXPECT_NEAR(p.g, 255 * uv.y, 6) << "at uv " << uv.x << ", " << uv.y;
    }
    EXPECT_EQ(PrintGLErrors(), 0);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(shader);
}

}  // namespace

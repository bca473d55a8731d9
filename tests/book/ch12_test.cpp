// Chapter 12 (texture mapping): the book's printed library calls, through its own headers and
// without a namespace, compile and do what the text says.
//   12.4  textureName = LoadTexture(filename, textureUnit); glActiveTexture/glBindTexture and
//         SetUniform(program, "textureImage", textureUnit); VertexAttribPointer for "pt" and "uv"
//   12.5  uvs[i] = .5*vec2(1+points[i].x, 1+points[i].y); mat4 t = Translate(dx, dy, 0)*Scale(s)
//         sent as "textureTransform"
//   12.7  Number(points[n], camera.fullview, n, vec3(1, 0, 0), 12)
//   13.8  "LoadTexture can be passed mipmap false" (chapter 13's only library call; its other printed
//         calls are GL and GLFW)
#include <gtest/gtest.h>

#include "BookCanvas.h"
#include "Camera.h"
#include "GLXtras.h"
#include "Misc.h"
#include "Numbers.h"
#include "VecMat.h"

namespace {

using bookcanvas::Rgb;

// A 64x64 image file: red where u < .5, green where u >= .5 (any v).
std::string HalfRedHalfGreenFile() {
    abinitio::Image image(64, 64);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            uint8_t *p = image.At(x, y);
            p[0] = x < 32 ? 255 : 0, p[1] = x < 32 ? 0 : 255, p[2] = 0, p[3] = 255;
        }
    std::string file = bookcanvas::TempPath("ch12_halves.png");
    EXPECT_TRUE(abinitio::WritePNG(file, image));
    return file;
}

const char *vertexShader = R"(
    #version 410 core
    in vec3 pt;
    in vec2 uv;
    out vec2 vuv;
    uniform mat4 textureTransform = mat4(1);
    void main() {
        vuv = (textureTransform*vec4(uv, 0, 1)).xy;
        gl_Position = vec4(pt, 1);
    }
)";
const char *pixelShader = R"(
    #version 410 core
    in vec2 vuv;
    out vec4 pColor;
    uniform sampler2D textureImage;
    void main() {
        float intensity = 1;
        vec3 texColor = texture(textureImage, vuv).rgb;  // ignore alpha
        pColor = vec4(intensity*texColor.rgb, 1);         // make opaque
    }
)";

// Sec. 12.4: the textured triangle, with the texture read by LoadTexture(filename, unit).
TEST(BookCh12, TexturedTriangle) {
    BOOK_CANVAS(canvas, 100, 100);
    std::string file = HalfRedHalfGreenFile();
    const char *filename = file.c_str();
    vec3 pts[] = {{-.4f, -.5f, 0}, {-.1f, .8f, 0}, {.6f, -.5f, 0}};
    vec2 uvs[] = {{0, 0}, {0, 1}, {1, 1}};
    GLuint vao = 0, vBuffer = 0;
    glGenVertexArrays(1, &vao);  // core profile: the book's code plus a VAO
    glBindVertexArray(vao);
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    int sizePts = sizeof(pts), sizeUvs = sizeof(uvs);
    glBufferData(GL_ARRAY_BUFFER, sizePts + sizeUvs, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizePts, pts);
    glBufferSubData(GL_ARRAY_BUFFER, sizePts, sizeUvs, uvs);
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    glUseProgram(program);

    int textureUnit = 0;     // use GPU buffer
    GLuint textureName = 0;  // default, assigned later
    textureName = LoadTexture(filename, textureUnit);
    ASSERT_NE(textureName, 0u);
    EXPECT_TRUE(glIsTexture(textureName)) << "the name stays valid: the caller owns the texture";

    glActiveTexture(GL_TEXTURE0 + textureUnit);
    glBindTexture(GL_TEXTURE_2D, textureName);
    SetUniform(program, "textureImage", textureUnit);
    VertexAttribPointer(program, "pt", 3, 0, (void *)0);
    VertexAttribPointer(program, "uv", 2, 0, (void *)sizeof(pts));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    abinitio::Image image = canvas.Read();
    // Near the first corner (uv (0, 0)) the texture is red; near the third (uv (1, 1)) green.
    Rgb nearFirst = bookcanvas::Pixel(image, 35, 28);  // the corners are at pixels (30, 25), (80, 25)
    Rgb nearThird = bookcanvas::Pixel(image, 74, 27);
    Rgb outside = bookcanvas::Pixel(image, 90, 90);
    EXPECT_GT(nearFirst.r, 200);
    EXPECT_LT(nearFirst.g, 60);
    EXPECT_GT(nearThird.g, 200);
    EXPECT_LT(nearThird.r, 60);
    EXPECT_EQ(outside.r + outside.g + outside.b, 0);
    EXPECT_EQ(PrintGLErrors(), 0);

    // Sec. 13.8: "LoadTexture can be passed mipmap false"; a missing file gives 0 (and a message).
    GLuint plain = LoadTexture(filename, 1, false);
    EXPECT_NE(plain, 0u);
    EXPECT_EQ(LoadTexture("no/such/file.png", 1), 0u);
    glDeleteTextures(1, &plain);
    glDeleteTextures(1, &textureName);
    glDeleteBuffers(1, &vBuffer);
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

// Sec. 12.5: uv-coordinates from the points normalized to +/- 1.
TEST(BookCh12, UvsFromPoints) {
    vec3 points[] = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {.5f, 0, .2f}};
    // vertex texture coordinates
    const int npoints = sizeof(points) / sizeof(vec3);
    vec2 uvs[npoints];
    for (int i = 0; i < npoints; i++) uvs[i] = .5 * vec2(1 + points[i].x, 1 + points[i].y);
    EXPECT_FLOAT_EQ(uvs[0].x, 0);
    EXPECT_FLOAT_EQ(uvs[1].x, 1);
    EXPECT_FLOAT_EQ(uvs[2].y, 1);
    EXPECT_FLOAT_EQ(uvs[3].x, .75f);
    EXPECT_FLOAT_EQ(uvs[3].y, .5f);
}

// Sec. 12.5: the texture transform, and sending it as the book does (from tests/gl's fragments test).
TEST(BookCh12, TextureTransformUniform) {
    std::string error;
    if (!abinitio::MakeHeadlessContextCurrent(abinitio::Profile::Core, &error))
        GTEST_SKIP() << "no OpenGL context: " << error;
    GLuint program = LinkProgramViaCode(&vertexShader, &pixelShader);
    ASSERT_NE(program, 0u);
    float dx = .1f, dy = .2f, s = 2;
    mat4 t = Translate(dx, dy, 0) * Scale(s);
    EXPECT_TRUE(SetUniform(program, "textureTransform", t));
    vec4 uv = t * vec4(.5f, .5f, 0, 1);
    EXPECT_NEAR(uv.x, 1.1f, 1e-5);
    EXPECT_NEAR(uv.y, 1.2f, 1e-5);
    // The uniform holds what was sent (SetUniform transposes the book's row-major mat4 for GLSL).
    float sent[16];
    glGetUniformfv(program, glGetUniformLocation(program, "textureTransform"), sent);
    EXPECT_NEAR(sent[12], dx, 1e-6);  // column 3, row 0 in GLSL's column-major order
    EXPECT_NEAR(sent[13], dy, 1e-6);
    EXPECT_NEAR(sent[0], s, 1e-6);
    DeleteProgram(program);
}

// Sec. 12.7: labelling each point with its number, in red, point size 12.
TEST(BookCh12, NumberPoints) {
    BOOK_CANVAS(canvas, 200, 200);
    Camera camera(200, 200, vec3(0, 0, 0), vec3(0, 0, -5));
    vec3 points[] = {{-.5f, -.5f, 0}, {.5f, .5f, 0}};
    int nPoints = 2;
    for (int n = 0; n < nPoints; n++)  // the book prints points[i]: its loop variable is n
        Number(points[n], camera.fullview, n, vec3(1, 0, 0), 12);
    abinitio::Image image = canvas.Read();
    auto red = [](Rgb p) { return p.r > 100 && p.g < 60 && p.b < 60; };
    for (vec3 p : points) {
        vec2 s = abinitio::ScreenPoint(p, camera.fullview, 200, 200);
        EXPECT_GT(bookcanvas::CountNear(image, s.x, s.y, 12, red), 3)
            << "a red number at " << s.x << ", " << s.y;
    }
    EXPECT_EQ(bookcanvas::CountNear(image, 100, 100, 10, red), 0) << "and nothing between them";
    EXPECT_EQ(PrintGLErrors(), 0);
}

}  // namespace

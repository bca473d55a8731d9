// Chapter 14 (bump mapping): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
//   14.1  GetNormals(filename): the normal map of a depth file, "normalPixels can now create a sample
//         map by calling LoadTexture" (the printed listing itself, with stbi_load(..., . . .) and
//         ReadTarga, is an outline of the library's code, not a program)
//   14.2  mat3 P = Transpose(mat3(p1, p2, p3)); mat3 T = Transpose(mat3(vec3(t1, 1), ...));
//         mat3 M = P*Invert(T); uAxis = normalize(M*vec3(1, 0, 0)); vAxis = normalize(M*vec3(0, 1, 0))
#include <gtest/gtest.h>

#include "BookCanvas.h"
#include "GLXtras.h"
#include "Misc.h"
#include "VecMat.h"

namespace {

// A 32x16 depth file: flat (0) on the left half, a ramp rising to the right on the right half.
std::string RampDepthFile() {
    abinitio::Image image(32, 16);
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 32; x++) {
            uint8_t v = x < 16 ? 0 : uint8_t((x - 16) * 16), *p = image.At(x, y);
            p[0] = p[1] = p[2] = v, p[3] = 255;
        }
    std::string file = bookcanvas::TempPath("ch14_ramp.png");
    EXPECT_TRUE(abinitio::WritePNG(file, image));
    return file;
}

// Sec. 14.1: GetNormals accepts a filename and gives the normals, encoded x, y, z as r, g, b.
TEST(BookCh14, GetNormalsFromFile) {
    std::string file = RampDepthFile();
    const char *depthFilename = file.c_str();
    int imgWidth = 0, imgHeight = 0;
    unsigned char *normalPixels = GetNormals(depthFilename, &imgWidth, &imgHeight);
    ASSERT_NE(normalPixels, nullptr);
    EXPECT_EQ(imgWidth, 32);
    EXPECT_EQ(imgHeight, 16);
    unsigned char *flat = normalPixels + 3 * (8 * imgWidth + 4);    // (4, 8): no slope
    unsigned char *slope = normalPixels + 3 * (8 * imgWidth + 24);  // (24, 8): rising in x
    EXPECT_NEAR(flat[0], 127, 1);
    EXPECT_NEAR(flat[1], 127, 1);
    EXPECT_EQ(flat[2], 255);  // [0,1] maps to blue
    // Height rises 16/255 a pixel over 2/32 a pixel: the normal leans toward -x, z = cos(atan(1.004)).
    float slopeX = (16 / 255.f) / (2 / 32.f), z = 1 / std::sqrt(1 + slopeX * slopeX);
    EXPECT_NEAR(slope[0], 127.5f * (1 - slopeX * z), 1.5f);
    EXPECT_NEAR(slope[1], 127, 1);
    EXPECT_NEAR(slope[2], 255 * z, 1.5f);
    delete[] normalPixels;

    EXPECT_EQ(GetNormals("no/such/depth.png"), nullptr) << "a missing file: null and a message";
}

// Sec. 14.1: "normalPixels can now create a sample map by calling LoadTexture".
TEST(BookCh14, NormalPixelsToTexture) {
    std::string why;
    if (!abinitio::MakeHeadlessContextCurrent(abinitio::Profile::Core, &why))
        GTEST_SKIP() << "no OpenGL context: " << why;
    std::string file = RampDepthFile();
    unsigned char *normalPixels = GetNormals(file.c_str());
    ASSERT_NE(normalPixels, nullptr);
    int normalUnit = 1;
    GLuint normalName = LoadTexture(normalPixels, normalUnit);
    ASSERT_NE(normalName, 0u);
    GLint w = 0, h = 0;
    glActiveTexture(GL_TEXTURE0 + normalUnit);
    glBindTexture(GL_TEXTURE_2D, normalName);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
    EXPECT_EQ(w, 32);
    EXPECT_EQ(h, 16);
    std::vector<unsigned char> texels(32 * 16 * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    size_t at = 8 * 32 + 24;
    EXPECT_EQ(texels[at * 4 + 0], normalPixels[at * 3 + 0]) << "the texture holds the normal pixels";
    EXPECT_EQ(texels[at * 4 + 2], normalPixels[at * 3 + 2]);
    delete[] normalPixels;
    glDeleteTextures(1, &normalName);

    unsigned char mine[12] = {};
    EXPECT_EQ(LoadTexture(mine, normalUnit), 0u) << "an array of unknown size: 0 and a message";
    EXPECT_EQ(PrintGLErrors(), 0);
}

// Sec. 14.2: the affine map M = P T^-1 from texture space to object space, and the u and v axes.
TEST(BookCh14, LocalOrientationWithinTriangle) {
    vec3 p1(0, 0, 0), p2(2, 0, 0), p3(0, 3, 1);
    vec2 t1(0, 0), t2(1, 0), t3(0, 1);
    mat3 P = Transpose(mat3(p1, p2, p3));
    mat3 T = Transpose(mat3(vec3(t1, 1), vec3(t2, 1), vec3(t3, 1)));
    mat3 M = P * Invert(T);
    vec3 uAxis = normalize(M * vec3(1, 0, 0));
    vec3 vAxis = normalize(M * vec3(0, 1, 0));
    vec3 m2 = M * vec3(t2, 1), m3 = M * vec3(t3, 1);
    EXPECT_NEAR(length(m2 - p2), 0, 1e-5) << "p2 = M t2";
    EXPECT_NEAR(length(m3 - p3), 0, 1e-5) << "p3 = M t3";
    EXPECT_NEAR(dot(uAxis, vec3(1, 0, 0)), 1, 1e-5);  // u runs from p1 to p2
    EXPECT_NEAR(dot(vAxis, normalize(vec3(0, 3, 1))), 1, 1e-5);
    mat4 m4 = Translate(1, 2, 3) * Scale(2);
    mat4 i4 = Invert(m4) * m4;
    EXPECT_NEAR(i4[0][0], 1, 1e-5);
    EXPECT_NEAR(i4[1][3], 0, 1e-5);
}

}  // namespace

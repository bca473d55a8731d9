// Texture: uploads land texel for texel (no row skew for odd widths), mipmaps average a fine pattern
// when minified, and missing or malformed files give errors naming them and never crash.
#include "abinitio/Texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "Harness.h"
#include "abinitio/ImageOps.h"

namespace abinitio::test {
namespace {

// A headless core context with GL errors counted; each test must end with none.
class TextureTest : public testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(CleanCoreContext()); }
    void TearDown() override { EXPECT_EQ(GLErrorCount(), 0); }

    // Draws `texture` (bound to unit 0) over a width x height target, uv 0..1 shifted by uvOffset.
    Image Draw(GLuint texture, int width, int height, vec2 uvOffset = vec2(0, 0)) {
        const char *vertex = R"(#version 410 core
            const vec2 pts[4] = vec2[4](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, 1));
            uniform vec2 offset;
            out vec2 vuv;
            void main() { vuv = (pts[gl_VertexID] + 1) / 2 + offset; gl_Position = vec4(pts[gl_VertexID], 0, 1); })";
        const char *pixel = R"(#version 410 core
            in vec2 vuv;
            uniform sampler2D image;
            out vec4 pColor;
            void main() { pColor = texture(image, vuv); })";
        Program program(LinkProgramViaCode(&vertex, &pixel));
        EXPECT_TRUE(program);
        RenderTarget target;
        std::string error;
        EXPECT_TRUE(target.Create(width, height, 0, &error)) << error;
        glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
        glViewport(0, 0, width, height);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        VertexArray vao;
        vao.Create();
        glUseProgram(program);
        SetUniform(program, "offset", uvOffset);
        SetUniform(program, "image", 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        return target.Read();
    }
};

TEST_F(TextureTest, TwoByTwoImageSampledAtTexelCentresGivesItsColours) {
    Image image(2, 2);
    const uint8_t colours[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
    for (int i = 0; i < 4; i++) std::copy(colours[i], colours[i] + 4, image.At(i % 2, i / 2));
    Texture texture = LoadTexture(image, 0, false);
    ASSERT_TRUE(texture);
    Image out = Draw(texture, 2, 2);
    for (int i = 0; i < 4; i++) {
        Rgb p = Pixel(out, i % 2, i / 2);
        EXPECT_TRUE(Near(p, colours[i][0], colours[i][1], colours[i][2], 1))
            << "texel " << i % 2 << "," << i / 2 << " read " << p.r << " " << p.g << " " << p.b;
    }
}

// A pixel unpack buffer the caller left bound would make the pixel pointer an offset into it: the
// upload reads the pixels given, with none bound, and binds the caller's again after.
TEST_F(TextureTest, UploadIgnoresAndKeepsACallersPixelUnpackBuffer) {
    Texture texture;
    {
        CallersPixelBuffer unpack(GL_PIXEL_UNPACK_BUFFER);  // too small for the image
        const uint8_t grey[3 * 3] = {10, 20, 30, 40, 200, 60, 70, 80, 90};
        texture = LoadTexture(grey, 3, 3, 1, 0, false);
        ASSERT_TRUE(texture);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        EXPECT_TRUE(unpack.StillBound());
    }
    Image out = Draw(texture, 3, 3);
    EXPECT_TRUE(Near(Pixel(out, 1, 1), 200, 200, 200, 1));
}

TEST_F(TextureTest, FiltersAndWrapAreSet) {
    Image board = Checkerboard(8, 2);
    GLint minFilter = 0, magFilter = 0, wrapS = 0, wrapT = 0;
    Texture mipmapped = LoadTexture(board, 0, true);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &minFilter);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &magFilter);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &wrapS);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &wrapT);
    EXPECT_EQ(minFilter, GL_LINEAR_MIPMAP_LINEAR);
    EXPECT_EQ(magFilter, GL_LINEAR);
    EXPECT_EQ(wrapS, GL_REPEAT);
    EXPECT_EQ(wrapT, GL_REPEAT);
    // Left bound on the unit asked for.
    Texture plain = LoadTexture(board, 3, false);
    GLint bound = 0, unit = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    EXPECT_EQ(unit, GL_TEXTURE3);
    EXPECT_EQ(GLuint(bound), plain.Id());
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &minFilter);
    EXPECT_EQ(minFilter, GL_LINEAR);
    glActiveTexture(GL_TEXTURE0);
}

// 3 RGB pixels make a 9-byte row: with GL's default 4-byte row alignment rows 1 and 2 would be skewed.
TEST_F(TextureTest, OddWidthRgbAndGreyImagesUploadWithoutRowSkew) {
    uint8_t rgb[3 * 3 * 3], grey[3 * 3];
    for (int i = 0; i < 9; i++) {
        rgb[3 * i] = uint8_t(20 + 25 * i), rgb[3 * i + 1] = uint8_t(230 - 20 * i),
                rgb[3 * i + 2] = uint8_t(i % 2 ? 200 : 10);
        grey[i] = uint8_t(10 + 28 * i);
    }
    Texture colour = LoadTexture(rgb, 3, 3, 3, 0, false);
    ASSERT_TRUE(colour);
    Image out = Draw(colour, 3, 3);
    for (int i = 0; i < 9; i++)
        EXPECT_TRUE(Near(Pixel(out, i % 3, i / 3), rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], 1))
            << "rgb texel " << i;
    Texture g = LoadTexture(grey, 3, 3, 1, 0, false);
    out = Draw(g, 3, 3);
    for (int i = 0; i < 9; i++) {
        EXPECT_TRUE(Near(Pixel(out, i % 3, i / 3), grey[i], grey[i], grey[i], 1)) << "grey texel " << i;
        EXPECT_EQ(int(out.At(i % 3, i / 3)[3]), 255) << "grey is opaque";
    }
}

// A checkerboard of 1-texel squares minified 8x: the mipmap level 3 texels are exact averages (grey);
// without mipmaps the samples see single texels. The quarter-texel shift keeps GL_LINEAR from landing
// exactly between two texels (which would average them by luck).
TEST_F(TextureTest, MipmappedFineCheckerMinifiesToGreyAndNearestDoesNot) {
    Image board = Checkerboard(256, 256);
    vec2 shift(.25f / 256, .25f / 256);
    auto greyFraction = [](const Image &image) {
        int grey = 0;
        for (int y = 0; y < image.height; y++)
            for (int x = 0; x < image.width; x++) grey += Near(Pixel(image, x, y), 128, 128, 128, 16);
        return double(grey) / (image.width * image.height);
    };
    Texture mipmapped = LoadTexture(board, 0, true);
    EXPECT_GT(greyFraction(Draw(mipmapped, 32, 32, shift)), .99);
    glBindTexture(GL_TEXTURE_2D, mipmapped);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_LT(greyFraction(Draw(mipmapped, 32, 32, shift)), .05);
    Texture plain = LoadTexture(board, 0, false);
    EXPECT_LT(greyFraction(Draw(plain, 32, 32, shift)), .05);
}

TEST_F(TextureTest, MissingFileIsNamedAndFallsBackToTheCheckerboard) {
    std::string error;
    Texture texture = LoadTexture("/nonexistent/picture.png", 0, true, &error);
    EXPECT_NE(error.find("/nonexistent/picture.png"), std::string::npos) << error;
    ASSERT_TRUE(texture) << "the default checkerboard stands in";
    Image out = Draw(texture, 256, 256);
    Rgb a = Pixel(out, 16, 16), b = Pixel(out, 48, 16);
    EXPECT_GT(Distance(a, b), 3 * 100) << "neighbouring squares differ";
    // The strict form fails and leaves the texture alone.
    Texture kept = DefaultTexture();
    GLuint before = kept.Id();
    EXPECT_FALSE(ReadTexture("/nonexistent/picture.png", kept, 0, true, &error));
    EXPECT_EQ(kept.Id(), before);
    // A good file loads with its size, and clears the error.
    std::string good = testing::TempDir() + "abinitio_texture_good.png";
    ASSERT_TRUE(WritePNG(good, Checkerboard(6, 3), &error)) << error;
    int w = 0, h = 0;
    EXPECT_TRUE(ReadTexture(good, kept, 0, true, &error, &w, &h)) << error;
    EXPECT_EQ(w, 6);
    EXPECT_EQ(h, 6);
    Texture loaded = LoadTexture(good, 0, true, &error);
    EXPECT_TRUE(loaded);
    EXPECT_TRUE(error.empty()) << error;
    std::remove(good.c_str());
}

// Files that are not images at all (written here) and the malformed ones of tests/data/bad.
TEST_F(TextureTest, MalformedFilesFailWithTheirNameOrLoadButNeverCrash) {
    std::string garbage = testing::TempDir() + "abinitio_texture_garbage.png";
    {
        std::ofstream out(garbage, std::ios::binary);
        out << "\x89PNG\r\n\x1a\n this is not really a PNG";
    }
    Texture texture;
    std::string error;
    EXPECT_FALSE(ReadTexture(garbage, texture, 0, true, &error));
    EXPECT_NE(error.find(garbage), std::string::npos) << error;
    EXPECT_FALSE(texture);
    std::remove(garbage.c_str());

    // The repository's copies, and the whole shared folder when it lies beside the checkout.
    std::vector<std::string> folders{std::string(ABINITIO_SOURCE_DIR) + "/tests/data/bad"};
    if (!SharedDir().empty()) folders.push_back(SharedDir() + "/assets/bad");
    for (const std::string &folder : folders) {
        int files = 0;
        for (const auto &entry : std::filesystem::recursive_directory_iterator(folder)) {
            std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".png" && ext != ".jpg")) continue;
            files++;
            std::string file = entry.path().string();
            Texture t;
            error.clear();
            int w = 0, h = 0;
            if (ReadTexture(file, t, 0, true, &error, &w, &h)) {
                EXPECT_TRUE(t) << file;
                EXPECT_GT(w * h, 0) << file;
            } else {
                EXPECT_NE(error.find(file), std::string::npos) << error;
                EXPECT_FALSE(t);
            }
            EXPECT_TRUE(LoadTexture(file, 0, true, &error)) << "LoadTexture always gives a texture: " << file;
        }
        EXPECT_GE(files, 5) << "too few .png or .jpg under " << folder;
    }
}

TEST_F(TextureTest, FindAssetFindsTheDefaultFontAndHonoursTheEnvironment) {
    std::string font = FindAsset("fonts/OpenSans-Regular.ttf");
    EXPECT_FALSE(font.empty());
    EXPECT_TRUE(FindAsset("fonts/no-such-font.ttf").empty());
    std::string dir = testing::TempDir() + "abinitio_assets";
    std::filesystem::create_directories(dir + "/fonts");
    { std::ofstream(dir + "/fonts/only-here.ttf") << "x"; }
    setenv("ABINITIO_ASSET_DIR", dir.c_str(), 1);
    EXPECT_EQ(FindAsset("fonts/only-here.ttf"), dir + "/fonts/only-here.ttf");
    unsetenv("ABINITIO_ASSET_DIR");
    EXPECT_TRUE(FindAsset("fonts/only-here.ttf").empty());
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace abinitio::test

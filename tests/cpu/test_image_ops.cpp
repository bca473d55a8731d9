// ImageOps: procedural images and GetNormals (sec. 14.1), height map to normal map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "abinitio/ImageOps.h"

using namespace abinitio;

namespace {

// A grey image whose value at (x, y) is f(x, y) (0..255).
template <class F>
Image GreyImage(int w, int h, F f) {
    Image image(w, h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = image.At(x, y);
            p[0] = p[1] = p[2] = uint8_t(f(x, y)), p[3] = 255;
        }
    return image;
}

// The angle in degrees between two vectors.
float AngleBetween(vec3 a, vec3 b) {
    return Degrees(std::acos(std::clamp(dot(normalize(a), normalize(b)), -1.f, 1.f)));
}

}  // namespace

TEST(ImageOps, FlatHeightMapGivesStraightUpNormals) {
    Image normals = GetNormals(GreyImage(16, 12, [](int, int) { return 90; }));
    ASSERT_EQ(normals.width, 16);
    ASSERT_EQ(normals.height, 12);
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            const uint8_t *p = normals.At(x, y);
            EXPECT_EQ(int(p[0]), 128) << x << "," << y;
            EXPECT_EQ(int(p[1]), 128) << x << "," << y;
            EXPECT_EQ(int(p[2]), 255) << x << "," << y;
            EXPECT_EQ(int(p[3]), 255);
        }
}

// Height rises 4/255 a pixel in x. Over the canonical square a pixel is 2/64 wide, so the slope is
// (4/255) / (2/64) and the normal leans toward -x by atan(slope), at the edges too (one-sided differences).
TEST(ImageOps, RampInXTiltsNormalsTowardMinusX) {
    const int w = 64;
    Image ramp = GreyImage(w, 8, [](int x, int) { return 4 * x; });
    for (float incline : {1.f, 2.f}) {
        Image normals = GetNormals(ramp, incline);
        float slope = incline * (4 / 255.f) / (2.f / w), expected = Degrees(std::atan(slope));
        for (int x : {0, 1, 31, 62, 63}) {
            vec3 n = DecodeNormal(normals.At(x, 4));
            EXPECT_LT(n.x, 0) << "x " << x;
            EXPECT_NEAR(n.y, 0, .01f) << "x " << x;
            EXPECT_NEAR(AngleBetween(n, vec3(0, 0, 1)), expected, 1.f) << "x " << x << " incline " << incline;
        }
    }
}

// Rows are bottom-up, so a height rising with the row index tilts normals toward -y (not +y).
TEST(ImageOps, RampInYTiltsNormalsTowardMinusY) {
    Image normals = GetNormals(GreyImage(8, 32, [](int, int y) { return 8 * y; }));
    vec3 n = DecodeNormal(normals.At(4, 16));
    EXPECT_LT(n.y, -.2f);
    EXPECT_NEAR(n.x, 0, .01f);
}

TEST(ImageOps, CheckerboardSquaresAlternate) {
    vec3 red(1, 0, 0), blue(0, 0, 1);
    Image board = Checkerboard(64, 8, red, blue);
    ASSERT_EQ(board.width, 64);
    ASSERT_EQ(board.height, 64);
    for (int sy = 0; sy < 8; sy++)
        for (int sx = 0; sx < 8; sx++) {
            const uint8_t *p = board.At(sx * 8 + 4, sy * 8 + 4);
            bool first = (sx + sy) % 2 == 0;
            EXPECT_EQ(int(p[0]), first ? 255 : 0) << sx << "," << sy;
            EXPECT_EQ(int(p[2]), first ? 0 : 255) << sx << "," << sy;
            EXPECT_EQ(int(p[3]), 255);
        }
    // Squares of one pixel alternate pixel by pixel.
    Image fine = Checkerboard(6, 6);
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 6; x++) EXPECT_EQ(int(fine.At(x, y)[0]), (x + y) % 2 ? 0 : 255) << x << "," << y;
}

TEST(ImageOps, NoiseIsDeterministicForASeedAndVariesWithIt) {
    Image a = NoiseHeightField(64, 4, 3, 7), b = NoiseHeightField(64, 4, 3, 7),
          c = NoiseHeightField(64, 4, 3, 8);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_NE(a.pixels, c.pixels);
    // It is a height field, not a constant: it spans a good part of 0..1, grey in every channel.
    float lo = 1, hi = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            const uint8_t *p = a.At(x, y);
            ASSERT_TRUE(p[0] == p[1] && p[1] == p[2]);
            lo = std::min(lo, Height(a, x, y)), hi = std::max(hi, Height(a, x, y));
        }
    EXPECT_LT(lo, .4f);
    EXPECT_GT(hi, .6f);
}

// The field wraps, so the step across the seam (last column to first) is as small as any other step.
TEST(ImageOps, NoiseTilesWithoutASeam) {
    const int n = 64;
    Image a = NoiseHeightField(n, 4, 3, 3);
    float seam = 0, inner = 0;
    for (int y = 0; y < n; y++) {
        seam = std::max(seam, std::fabs(Height(a, n - 1, y) - Height(a, 0, y)));
        for (int x = 0; x + 1 < n; x++)
            inner = std::max(inner, std::fabs(Height(a, x + 1, y) - Height(a, x, y)));
    }
    EXPECT_LE(seam, inner * 1.5f + 1 / 255.f);
}

TEST(ImageOps, NormalsFromAMissingFileNameIt) {
    Image normals;
    std::string error;
    EXPECT_FALSE(GetNormals("/nonexistent/height.png", normals, 1, &error));
    EXPECT_NE(error.find("/nonexistent/height.png"), std::string::npos) << error;
}

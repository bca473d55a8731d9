// JPEG and PNG decoding through libjpeg-turbo and libpng: good files decode to the right pixels,
// malformed ones (tests/data/bad/image_*) are refused with one message naming the file and the problem.
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "abinitio/Image.h"

using namespace abinitio;

namespace {

const std::string kData = ABINITIO_SOURCE_DIR "/tests/data/";

// Reads a fixture that must fail and returns the message.
std::string Refusal(const std::string &name) {
    Image image;
    std::string error;
    EXPECT_FALSE(ReadImage(kData + name, image, &error)) << name;
    EXPECT_NE(error.find(kData + name + ": "), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;  // one line
    return error;
}

}  // namespace

TEST(ImageDecoders, ColourJpegDecodesBottomRowFirst) {
    // written red across (x * 17) and blue down (y * 36, top row 0), quality 95
    Image image;
    std::string error;
    ASSERT_TRUE(ReadImage(kData + "image_small.jpg", image, &error)) << error;
    ASSERT_EQ(image.width, 16);
    ASSERT_EQ(image.height, 8);
    const uint8_t *topLeft = image.At(0, 7), *bottomRight = image.At(15, 0);
    EXPECT_NEAR(topLeft[0], 0, 20);  // chroma is subsampled: a few steps off on so small a picture
    EXPECT_NEAR(topLeft[2], 0, 20);
    EXPECT_NEAR(bottomRight[0], 255, 20);
    EXPECT_NEAR(bottomRight[2], 252, 20);
    EXPECT_EQ(bottomRight[3], 255);
}

TEST(ImageDecoders, GreyProgressiveJpegDecodesToGreyRgba) {
    Image image;
    std::string error;
    ASSERT_TRUE(ReadImage(kData + "image_small_grey_progressive.jpg", image, &error)) << error;
    ASSERT_EQ(image.width, 16);
    const uint8_t *p = image.At(8, 3);
    EXPECT_NEAR(p[0], 8 * 17, 10);
    EXPECT_EQ(p[0], p[1]);
    EXPECT_EQ(p[1], p[2]);
    EXPECT_EQ(p[3], 255);
}

TEST(ImageDecoders, SixteenBitPngKeepsItsValuesScaledTo8Bits) {
    // top row 0x8080 grey, bottom row (0xffff, 0, 0x4040): plain scaling, as stb gave, no gamma change
    Image image;
    std::string error;
    ASSERT_TRUE(ReadImage(kData + "image_rgb_16bit.png", image, &error)) << error;
    ASSERT_EQ(image.width, 4);
    ASSERT_EQ(image.height, 2);
    EXPECT_NEAR(image.At(1, 1)[0], 128, 1);
    EXPECT_NEAR(image.At(1, 0)[0], 255, 1);
    EXPECT_NEAR(image.At(1, 0)[1], 0, 1);
    EXPECT_NEAR(image.At(1, 0)[2], 64, 1);
    EXPECT_EQ(image.At(1, 0)[3], 255);
}

TEST(ImageDecoders, JpegWhoseHuffmanCountsOverrunTheTableIsRefused) {
    // 9 bytes whose DHT counts add up to 510 codes: Debian 12's stb writes past its 257-entry
    // table on it (upstream stb issue 1291) and says only "bad code lengths"
    std::string error = Refusal("bad/image_jpeg_huffman_overflow.jpg");
    EXPECT_NE(error.find("JPEG data is corrupt"), std::string::npos) << error;
    EXPECT_EQ(error.find("bad code lengths"), std::string::npos) << error;
}

TEST(ImageDecoders, MalformedJpegsAreRefusedInWords) {
    EXPECT_NE(Refusal("bad/image_jpeg_truncated.jpg").find("JPEG data is corrupt"), std::string::npos);
    EXPECT_NE(Refusal("bad/image_jpeg_only_start.jpg").find("JPEG data is corrupt"), std::string::npos);
    std::string huge = Refusal("bad/image_jpeg_huge_header.jpg");  // 65000 x 65000 declared
    EXPECT_NE(huge.find("65000 x 65000"), std::string::npos) << huge;
    EXPECT_NE(huge.find("limit"), std::string::npos) << huge;
}

TEST(ImageDecoders, MalformedPngsAreRefusedInWords) {
    for (const char *name :
         {"bad/image_png_truncated.png", "bad/image_png_bad_crc.png", "bad/image_png_bad_deflate.png"})
        EXPECT_NE(Refusal(name).find("PNG data is corrupt: "), std::string::npos) << name;
    std::string huge = Refusal("bad/image_png_huge_header.png");
    EXPECT_NE(huge.find("12000 x 12000"), std::string::npos) << huge;
}

TEST(ImageDecoders, AssetImagesDecodeAsStbDecodedThem) {
    // the textures the demos and goldens use: PNGs bit for bit, JPEGs within a few levels (two
    // decoders' rounding in the inverse DCT and chroma upsampling)
    for (const char *name : {"meshes/spot/spot_texture.png", "textures/chelsea.png", "textures/uvtest.png",
                             "textures/earth/land_shallow_topo_2048.jpg"}) {
        std::string path = ABINITIO_SOURCE_DIR "/assets/" + std::string(name), error;
        Image image;
        ASSERT_TRUE(ReadImage(path, image, &error)) << error;
        int w = 0, h = 0, n = 0;
        uint8_t *stb = stbi_load(path.c_str(), &w, &h, &n, 4);
        ASSERT_TRUE(stb) << name;
        ASSERT_EQ(image.width, w);
        ASSERT_EQ(image.height, h);
        int worst = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                for (int c = 0; c < 4; c++)
                    worst = std::max(worst,
                                     std::abs(image.At(x, h - 1 - y)[c] - stb[(size_t(y) * w + x) * 4 + c]));
        stbi_image_free(stb);
        EXPECT_LE(worst, std::string(name).ends_with(".png") ? 0 : 4) << name;
    }
}

TEST(ImageDecoders, TgaAndBmpAreReadButNotStbsOtherFormats) {
    std::string dir = testing::TempDir(), error;
    // a 2 x 1 uncompressed 24-bit TGA, bottom row first: blue-green-red bytes
    std::string tga = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1, 0, 24, 0};
    tga += std::string{char(255), 0, 0, 0, 0, char(255)};
    std::ofstream(dir + "abinitio_small.tga", std::ios::binary) << tga;
    Image image;
    ASSERT_TRUE(ReadImage(dir + "abinitio_small.tga", image, &error)) << error;
    ASSERT_EQ(image.width, 2);
    EXPECT_EQ(image.At(0, 0)[2], 255);  // blue
    EXPECT_EQ(image.At(1, 0)[0], 255);  // red
    std::ofstream(dir + "abinitio_small.gif", std::ios::binary) << "GIF89a\x01\x00\x01\x00\x00\x00\x00;";
    EXPECT_FALSE(ReadImage(dir + "abinitio_small.gif", image, &error));
    EXPECT_NE(error.find(": it is a GIF image (PNG, JPEG, BMP and TGA are read)"), std::string::npos)
        << error;
}

// Image read/write and the golden-image comparison.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "abinitio/Image.h"

using namespace abinitio;

static Image Gradient(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = image.At(x, y);
            p[0] = uint8_t(x * 255 / (w - 1)), p[1] = uint8_t(y * 255 / (h - 1)), p[2] = 40, p[3] = 255;
        }
    return image;
}

TEST(Image, PngRoundTripKeepsPixelsAndBottomUpRows) {
    Image image = Gradient(17, 9);
    std::string path = testing::TempDir() + "abinitio_roundtrip.png", error;
    ASSERT_TRUE(WritePNG(path, image, &error)) << error;
    Image back;
    ASSERT_TRUE(ReadImage(path, back, &error)) << error;
    EXPECT_EQ(back.width, 17);
    EXPECT_EQ(back.height, 9);
    EXPECT_EQ(back.pixels, image.pixels);
    EXPECT_EQ(back.At(0, 8)[1], 255);  // row 0 is the bottom: the top row has y = h - 1
    std::remove(path.c_str());
}

TEST(Image, UnwritableAndUnreadablePathsAreNamed) {
    std::string error;
    EXPECT_FALSE(WritePNG("/nonexistent-dir/x.png", Gradient(4, 4), &error));
    EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos) << error;
    Image image;
    EXPECT_FALSE(ReadImage("/nonexistent-dir/x.png", image, &error));
    EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos) << error;
    EXPECT_FALSE(WritePNG(testing::TempDir() + "empty.png", Image(), &error));
}

TEST(Image, GarbageFileIsAnErrorNotACrash) {
    std::string path = testing::TempDir() + "abinitio_garbage.png", error;
    std::ofstream(path) << "not a png at all";
    Image image;
    EXPECT_FALSE(ReadImage(path, image, &error));
    EXPECT_NE(error.find(path), std::string::npos);
    std::remove(path.c_str());
}

TEST(Image, CompareCountsPixelsBeyondTolerance) {
    Image a = Gradient(10, 10), b = a;
    ImageDiff same = CompareImages(a, b, 0);
    EXPECT_TRUE(same.sameSize);
    EXPECT_EQ(same.maxDifference, 0);
    EXPECT_EQ(same.failingFraction, 0);
    b.At(3, 3)[0] += 10;   // within a tolerance of 16
    b.At(5, 5)[2] += 100;  // beyond it
    ImageDiff d = CompareImages(b, a, 16);
    EXPECT_EQ(d.maxDifference, 100);
    EXPECT_DOUBLE_EQ(d.failingFraction, 0.01);
    EXPECT_EQ(d.diff.At(5, 5)[0], 255);  // the failing pixel is marked red in the diff image
    EXPECT_EQ(d.diff.At(5, 5)[1], 0);
    EXPECT_LT(d.diff.At(3, 3)[0], 255);
}

TEST(Image, DifferentSizesFailCompletely) {
    ImageDiff d = CompareImages(Gradient(10, 10), Gradient(10, 11), 16);
    EXPECT_FALSE(d.sameSize);
    EXPECT_EQ(d.failingFraction, 1);
}

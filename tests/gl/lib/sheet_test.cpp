// The contact sheet (`abinitio gallery --sheet`): a grid of every demo's default picture, each with
// its id written under it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>

#include "../Harness.h"
#include "abinitio/ContactSheet.h"

namespace abinitio::test {
namespace {

// The width x height part of image whose lower left corner is (x, y).
Image Crop(const Image &image, int x, int y, int width, int height) {
    Image part(width, height);
    for (int row = 0; row < height; row++)
        for (int col = 0; col < width; col++) std::copy_n(image.At(x + col, y + row), 4, part.At(col, row));
    return part;
}

// How many pixels of image are brighter than 200 in every channel (the labels' white text).
int WhitePixels(const Image &image) {
    int n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) n += Near(Pixel(image, x, y), 255, 255, 255, 55);
    return n;
}

struct Sheet {
    Image image;
    SheetLayout layout;
};

// Three demos, two to a row, 96x48 each: clear and chessboard on top, triangle below, one empty cell.
const Sheet &ThreeDemoSheet() {
    static Sheet sheet = [] {
        Sheet s;
        s.layout.cellWidth = 96, s.layout.cellHeight = 48, s.layout.columns = 2, s.layout.time = 1;
        std::vector<std::string> failed;
        std::string error;
        EXPECT_TRUE(RenderContactSheet({FindDemo("clear"), FindDemo("chessboard"), FindDemo("triangle")},
                                       s.layout, s.image, &failed, &error))
            << error;
        EXPECT_TRUE(failed.empty()) << failed.front();
        return s;
    }();
    return sheet;
}

TEST(Sheet, GridHasOneCellPerDemoAndALabelUnderEach) {
    const Sheet &s = ThreeDemoSheet();
    EXPECT_EQ(s.image.width, 2 * 96);
    EXPECT_EQ(s.image.height, 2 * (48 + kSheetLabelHeight));
}

// A cell is the demo's own picture at the cell's size, as `render` makes it.
TEST(Sheet, CellMatchesTheDemosRender) {
    const Sheet &s = ThreeDemoSheet();
    ASSERT_EQ(s.image.height, 2 * (48 + kSheetLabelHeight));
    Image triangle = Render("triangle", "", 96, 48, 1), chessboard = Render("chessboard", "", 96, 48, 1);
    int top = 48 + 2 * kSheetLabelHeight;  // the top row's pictures start above its labels
    ImageDiff bottomLeft = CompareImages(Crop(s.image, 0, kSheetLabelHeight, 96, 48), triangle, 2);
    ImageDiff topRight = CompareImages(Crop(s.image, 96, top, 96, 48), chessboard, 2);
    EXPECT_EQ(bottomLeft.failingFraction, 0) << "the triangle's cell";
    EXPECT_EQ(topRight.failingFraction, 0) << "the chessboard's cell";
    // The negative control: the chessboard is not the triangle.
    EXPECT_GT(CompareImages(Crop(s.image, 96, top, 96, 48), triangle, 2).failingFraction, .2);
}

// Under each picture its id in white on dark grey: different ids, different strips; no id, no text.
TEST(Sheet, LabelsNameTheDemos) {
    const Sheet &s = ThreeDemoSheet();
    ASSERT_EQ(s.image.height, 2 * (48 + kSheetLabelHeight));
    int topLabels = 48 + kSheetLabelHeight;
    Image clear = Crop(s.image, 0, topLabels, 96, kSheetLabelHeight);
    Image chessboard = Crop(s.image, 96, topLabels, 96, kSheetLabelHeight);
    Image triangle = Crop(s.image, 0, 0, 96, kSheetLabelHeight);
    Image empty = Crop(s.image, 96, 0, 96, kSheetLabelHeight);
    EXPECT_TRUE(Near(Pixel(clear, 94, 1), 31, 31, 31)) << "dark background";
    EXPECT_GT(WhitePixels(clear), 20);
    // "chessboard" has twice the letters of "clear": about twice the ink.
    EXPECT_GT(WhitePixels(chessboard), WhitePixels(clear) * 3 / 2);
    EXPECT_GT(CompareImages(clear, triangle, 16).failingFraction, .05);
    EXPECT_EQ(WhitePixels(empty), 0);
}

// The command: the whole registry at 24x24, eight to a row, into one PNG of the grid's size.
TEST(Sheet, GalleryWritesTheSheet) {
    std::string path = OutputDir() + "/sheet.png";
    std::remove(path.c_str());
    std::string command = std::string(ABINITIO_TOOL) + " gallery --sheet " + path + " --size 24x24 2>&1";
    FILE *pipe = popen(command.c_str(), "r");
    ASSERT_TRUE(pipe);
    std::string output;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
    int status = pclose(pipe);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
    Image sheet;
    std::string error;
    ASSERT_TRUE(ReadImage(path, sheet, &error)) << error;
    int rows = (int(Demos().size()) + 7) / 8;
    EXPECT_EQ(sheet.width, 8 * 24);
    EXPECT_EQ(sheet.height, rows * (24 + kSheetLabelHeight));
}

}  // namespace
}  // namespace abinitio::test

// Probes of text's lines of different sizes (ch. 17): the six lines at the upper left are six bands of
// ink, none touching the next, and the 16-pixel Hack line sits below the 40-pixel line by at least
// that line's descent (a quarter of its size): the spacing comes from the fonts' metrics, the upper
// line's descent plus the lower line's ascent, not from the lower line's height alone.
#include <vector>

#include "../Harness.h"

namespace abinitio::test {
namespace {

constexpr int kSize = 400;  // TextScale is 1 here: sizes are the demo's pixels

bool IsInk(Rgb p) { return p.r < 150 && p.b < 190; }  // dark blue ink on the cream background

PROBE_TEST("text", TextLinesOfDifferentSizesNeverCrowd) {
    Image image = Render("text", "", kSize, kSize, 0);
    ASSERT_FALSE(image.Empty());
    // rows with ink, from the top down, left of the cube
    struct Band {
        int top, bottom;  // rows counted from the top, inclusive
    };
    std::vector<Band> bands;
    for (int row = 0; row < kSize / 2 + 20; row++) {
        bool ink = false;
        for (int x = 0; x < 180 && !ink; x++) ink = IsInk(Pixel(image, x, kSize - 1 - row));
        if (!ink) continue;
        if (!bands.empty() && bands.back().bottom == row - 1)
            bands.back().bottom = row;
        else
            bands.push_back({row, row});
    }
    ASSERT_EQ(bands.size(), 6u) << "the six lines are not six separate bands of ink";
    for (size_t i = 1; i < bands.size(); i++)
        EXPECT_GE(bands[i].top - bands[i - 1].bottom, 3) << "line " << i + 1 << " crowds the one above";
    // "Sans 40" has no descenders: the blank below it is where they would go, and more
    EXPECT_GE(bands[4].top - bands[3].bottom, 10) << "the 16-pixel line crowds the 40-pixel one";
}

}  // namespace
}  // namespace abinitio::test

// Probes of clear (sec 2.3): the window is cleared green everywhere.
#include "Harness.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

PROBE_TEST("clear", ClearIsGreenEverywhere) {
    Image image = Render("clear", "", 300, 300);
    ASSERT_FALSE(image.Empty());
    EXPECT_EQ(CountPixels(image, [](Rgb p) { return !Near(p, 0, 255, 0, 0); }), 0)
        << "pixels that are not green";
}

}  // namespace
}  // namespace abinitio::test

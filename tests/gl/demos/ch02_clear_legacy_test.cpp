// Probes of clear-legacy (sec 2.2, the compatibility profile): cleared green everywhere, as clear is.
#include "Harness.h"
#include "probes/Pixels.h"

namespace abinitio::test {
namespace {

using namespace probes;

PROBE_TEST("clear-legacy", LegacyClearIsGreenEverywhere) {
    SKIP_UNLESS_DEMO_CAN_RUN("clear-legacy");
    Image image = Render("clear-legacy", "", 300, 300);
    ASSERT_FALSE(image.Empty());
    EXPECT_EQ(CountPixels(image, [](Rgb p) { return !Near(p, 0, 255, 0, 0); }), 0)
        << "pixels that are not green";
}

}  // namespace
}  // namespace abinitio::test

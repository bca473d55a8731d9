// Probes of info (sec 2.4): the GL information text names the renderer and the tessellation limit, and the
// picture shows it as light text on the dark background from the top down.
#include "Harness.h"

namespace abinitio::test {
namespace {

PROBE_TEST("info", InfoShowsTheRenderer) {
    std::string text = GLInfoText();
    std::string renderer = reinterpret_cast<const char *>(glGetString(GL_RENDERER));
    EXPECT_NE(text.find("renderer:"), std::string::npos);
    EXPECT_NE(text.find(renderer), std::string::npos) << text;
    EXPECT_NE(text.find("max tessellation level:"), std::string::npos);
    // The picture: light text on the dark background, more of it near the top (the title) than at the bottom.
    Image image = Render("info", "", 400, 300);
    ASSERT_FALSE(image.Empty());
    auto textPixels = [&](int y0, int y1) {
        int n = 0;
        for (int y = y0; y < y1; y++)
            for (int x = 0; x < image.width; x++) n += Pixel(image, x, y).r > 128;
        return n;
    };
    EXPECT_GT(textPixels(260, 300), 50) << "no title text";
    EXPECT_EQ(textPixels(0, 30), 0) << "text where the listing should have ended";
}

}  // namespace
}  // namespace abinitio::test

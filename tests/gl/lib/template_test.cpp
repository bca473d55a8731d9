// demos/_template.cpp, the file a new demo starts from, compiled and run as a demo. Its registration is
// turned into a function instead of entering the registry (where it would want a golden image and
// show up in `list`), then rendered headless and probed: the template must build and work as copied.
#include <gtest/gtest.h>

#include "../Harness.h"
#include "abinitio/Demo.h"

// The template's ABINITIO_DEMO(T, {...}) becomes TemplateInfo(), the DemoInfo it would register.
#undef ABINITIO_DEMO
#define ABINITIO_DEMO(T, ...)                                                  \
    ::abinitio::DemoInfo TemplateInfo() {                                      \
        ::abinitio::DemoInfo info = __VA_ARGS__;                               \
        info.create = [] { return std::unique_ptr<::abinitio::Demo>(new T); }; \
        return info;                                                           \
    }
#include "../../../demos/_template.cpp"

namespace abinitio::test {
namespace {

// The template rendered at 128x128 after an events script; empty (and a failure) on any error.
Image RenderTemplate(const std::string &variant, const std::string &events = "") {
    static const DemoInfo info = TemplateInfo();
    RenderRequest r;
    r.info = &info;
    r.variant = variant;
    r.width = r.height = 128;
    r.time = 1;
    std::string error;
    EXPECT_TRUE(ParseEvents(events, r.events, &error)) << error;
    RenderResult result;
    EXPECT_TRUE(RenderDemo(r, result, &error)) << error;
    EXPECT_EQ(result.glErrors, 0);
    return result.image;
}

// The pixel at clip coordinates (x, y) of a 128x128 picture.
Rgb At(const Image &image, float x, float y) { return Pixel(image, int((x + 1) * 64), int((y + 1) * 64)); }

bool Colourful(Rgb p) { return std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}) > 40; }

TEST(Template, RegistersWhatANewDemoNeeds) {
    DemoInfo info = TemplateInfo();
    EXPECT_FALSE(info.id.empty());
    EXPECT_GT(info.chapter, 0);
    EXPECT_FALSE(info.section.empty());
    EXPECT_FALSE(info.title.empty());
    EXPECT_FALSE(info.keys.empty());
    EXPECT_TRUE(info.HasVariant("grey"));
    EXPECT_TRUE(info.create && info.create());
    EXPECT_EQ(FindDemo(info.id), nullptr) << "the template must stay out of the demos";
}

// A colourful triangle (the points of sec. 4.3) on white; the grey variant shows it in greys.
TEST(Template, DrawsTheTriangleAndItsVariant) {
    Image image = RenderTemplate("");
    ASSERT_FALSE(image.Empty());
    EXPECT_TRUE(Near(At(image, -.95f, .95f), 255, 255, 255)) << "background";
    EXPECT_TRUE(Colourful(At(image, -.1f, -.1f))) << "inside the triangle";
    Image grey = RenderTemplate("grey");
    ASSERT_FALSE(grey.Empty());
    Rgb g = At(grey, -.1f, -.1f);
    EXPECT_FALSE(Colourful(g));
    EXPECT_LT(g.r, 230) << "grey, not the white background";
}

// A drag moves the triangle with the cursor (its mouse callbacks); R puts it back (its key callback).
TEST(Template, DragMovesItAndRPutsItBack) {
    std::string drag = DragScript(vec2(60, 60), vec2(92, 60));  // 32 pixels: half a clip unit right
    Image moved = RenderTemplate("", drag);
    ASSERT_FALSE(moved.Empty());
    EXPECT_TRUE(Near(At(moved, -.1f, -.1f), 255, 255, 255)) << "the triangle left this point";
    EXPECT_TRUE(Colourful(At(moved, .4f, -.1f))) << "and came here";
    Image back = RenderTemplate("", drag + "; 0.5 key R");
    ASSERT_FALSE(back.Empty());
    EXPECT_TRUE(Colourful(At(back, -.1f, -.1f)));
}

}  // namespace
}  // namespace abinitio::test

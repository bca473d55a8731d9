// Text: FreeType glyphs from one atlas, one draw call a string, at pixel positions, at projected
// 3-D points and under any transform; the default font needs no configuration and stands in for bad ones.
#include "abinitio/Text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "Harness.h"
#include "abinitio/Camera.h"

namespace abinitio::test {
namespace {

// The box around the pixels brighter than a threshold, and how many there are.
struct Ink {
    int count = 0, x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Ink FindInk(const Image &image, int threshold = 40) {
    Ink ink;
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            Rgb p = Pixel(image, x, y);
            if (std::max({p.r, p.g, p.b}) <= threshold) continue;
            ink.count++;
            ink.x0 = std::min(ink.x0, x), ink.y0 = std::min(ink.y0, y);
            ink.x1 = std::max(ink.x1, x), ink.y1 = std::max(ink.y1, y);
        }
    return ink;
}

// A headless core context drawing into a black width x height target; no GL errors allowed.
class TextTest : public testing::Test {
protected:
    static constexpr int width = 480, height = 160;
    RenderTarget target;

    void SetUp() override {
        std::string error;
        ASSERT_TRUE(CleanCoreContext());
        ASSERT_TRUE(SetCharacterSet("", 32, &error)) << error;
        Clear();
    }
    void TearDown() override { EXPECT_EQ(GLErrorCount(), 0); }
    // (Re)makes the target at w x h, binds it with a matching viewport and clears it to black.
    void Clear(int w = width, int h = height) {
        std::string error;
        ASSERT_TRUE(target.Create(w, h, 0, &error)) << error;
        glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
        glViewport(0, 0, w, h);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
};

TEST_F(TextTest, DefaultFontIsFoundWithoutConfiguration) {
    std::string file = DefaultFontFile();
    EXPECT_NE(file.find("OpenSans-Regular.ttf"), std::string::npos) << file;
    EXPECT_NE(MonospaceFontFile().find("Hack-Regular.ttf"), std::string::npos) << MonospaceFontFile();
    EXPECT_EQ(GetFont(32).File(), file);
}

TEST_F(TextTest, TextLandsInsideItsBoxInItsColour) {
    const float x = 30, y = 50, size = 40;
    float w = TextWidth("Hello", size);
    ASSERT_GT(w, size);
    RenderText(x, y, vec3(1, 1, 0), size, "Hello");
    Image image = target.Read();
    Ink ink = FindInk(image);
    ASSERT_GT(ink.count, 200);
    // Nothing outside the box (x, y)..(x + width, y + size), give or take a pixel of antialiasing.
    EXPECT_GE(ink.x0, x - 1);
    EXPECT_LE(ink.x1, x + w + 1);
    EXPECT_GE(ink.y0, y - 1);
    EXPECT_LE(ink.y1, y + size + 1);
    // It fills most of the box: the letters stand on the baseline and reach up to the cap height.
    EXPECT_LE(ink.x0, x + 6);
    EXPECT_GE(ink.x1, x + w - 8);
    EXPECT_LE(ink.y0, y + 1);
    EXPECT_GE(ink.y1, y + .6f * size);
    // Every pixel is the colour asked for (yellow) times its coverage, and the solid ones are pure yellow.
    int solid = 0;
    for (int py = ink.y0; py <= ink.y1; py++)
        for (int px = ink.x0; px <= ink.x1; px++) {
            Rgb p = Pixel(image, px, py);
            EXPECT_TRUE(std::abs(p.r - p.g) <= 2 && p.b <= 2)
                << px << "," << py << ": " << p.r << " " << p.g << " " << p.b;
            solid += Near(p, 255, 255, 0, 4);
        }
    EXPECT_GT(solid, 100);
}

TEST_F(TextTest, WidthsAddUpWithoutKerning) {
    for (float size : {12.f, 24.f, 33.f, 100.f}) {
        float h = TextWidth("H", size), hhhh = TextWidth("HHHH", size);
        EXPECT_GT(h, .4f * size) << size;
        EXPECT_NEAR(hhhh, 4 * h, 1.f) << size;
        EXPECT_GT(TextWidth("Hello, world", size), TextWidth("Hello", size)) << size;
        EXPECT_GT(TextWidth("WWW", size), TextWidth("iii", size)) << size;
    }
    EXPECT_NEAR(TextWidth("H", 48), 2 * TextWidth("H", 24), 2.f) << "width scales with size";
    EXPECT_EQ(TextWidth("", 20), 0);
    EXPECT_NEAR(TextWidth("Hi\nHello", 20), TextWidth("Hello", 20), .01f) << "the widest line";
}

// One atlas per font and size, and one draw call (two triangles per visible glyph, between pixels;
// one quad at whole pixels, from the string's own texture) per string.
TEST_F(TextTest, OneAtlasPerSizeAndOneDrawCallPerString) {
    RenderText(10, 10, vec3(1, 1, 1), 27, "warm up");  // the 27-pixel atlas is built here, if not before
    TextStats before = GetTextStats();
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_PRIMITIVES_GENERATED, query);
    RenderText(10.5f, 40, vec3(1, 1, 1), 27, "HHHH H");
    glEndQuery(GL_PRIMITIVES_GENERATED);
    GLuint primitives = 0, wholePixels = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &primitives);
    glBeginQuery(GL_PRIMITIVES_GENERATED, query);
    RenderText(10, 80, vec3(1, 1, 1), 27, "%s number %d", "another string,", 2);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &wholePixels);
    glDeleteQueries(1, &query);
    TextStats after = GetTextStats();
    EXPECT_EQ(after.atlasesBuilt, before.atlasesBuilt) << "the atlas is built once";
    EXPECT_EQ(after.drawCalls, before.drawCalls + 2) << "one draw call per string";
    EXPECT_EQ(primitives, 10u) << "5 glyph quads (the space has none)";
    EXPECT_EQ(wholePixels, 2u) << "one quad of the string's own texture";
    Font &font = GetFont(27);
    EXPECT_TRUE(font.Atlas());
    EXPECT_EQ(font.PixelHeight(), 27);
    EXPECT_GT(font.AtlasWidth() * font.AtlasHeight(), 0);
    EXPECT_EQ(&GetFont(27.2f), &font) << "sizes that round alike share an atlas";
}

// A string at a whole-pixel position comes from its own coverage texture, composed when first seen:
// one quad, the same every time, and the picture of its glyphs drawn one by one (which a warp, even
// one that changes nothing, asks for) to within a level where glyphs' ink overlaps. Between pixels, or
// rotated, it is drawn glyph by glyph.
TEST_F(TextTest, StringAtWholePixelsComesFromItsOwnTextureAndLooksTheSame) {
    struct Place {
        float x, y;
        mat4 transform;
        bool cached;
    };
    mat4 screen = ScreenMode(width, height);
    const Place places[] = {
        {20, 60, screen, true},         // whole pixels
        {20.3f, 60.6f, screen, false},  // between pixels
        {0, 0, screen * Translate(240, 20, 0) * RotateZ(30) * Translate(-120, 0, 0), false},  // rotated
    };
    auto unchanged = [](vec2 p) { return vec3(p.x, p.y, 0); };
    for (const Place &p : places) {
        std::string s = "AVAW ford, gyp! {Tj} fj 0123 " + std::to_string(&p - places);  // fresh each time
        auto draw = [&](GLuint &primitives, bool warped) {
            Clear();
            GLuint query = 0;
            glGenQueries(1, &query);
            glBeginQuery(GL_PRIMITIVES_GENERATED, query);
            mat4 t = p.transform * Translate(p.x, p.y, 0);
            if (warped)
                GetFont(27).Draw(s, t, vec3(1, 1, 1), 27, unchanged);
            else
                GetFont(27).Draw(s, t, vec3(1, 1, 1), 27);
            glEndQuery(GL_PRIMITIVES_GENERATED);
            glGetQueryObjectuiv(query, GL_QUERY_RESULT, &primitives);
            glDeleteQueries(1, &query);
            return target.Read();
        };
        TextStats before = GetTextStats();
        GLuint glyphCount = 0, first = 0, second = 0;
        Image glyphs = draw(glyphCount, true), once = draw(first, false), again = draw(second, false);
        EXPECT_EQ(GetTextStats().stringsComposed, before.stringsComposed + (p.cached ? 1 : 0)) << s;
        EXPECT_EQ(GetTextStats().drawCalls, before.drawCalls + 3) << "one draw call each time";
        EXPECT_GT(glyphCount, 40u) << "two triangles per glyph";
        EXPECT_EQ(first, p.cached ? 2u : glyphCount) << s;
        EXPECT_EQ(second, first) << s;
        int differing = 0, unequal = 0;
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++) {
                Rgb a = Pixel(glyphs, x, y), b = Pixel(once, x, y), c = Pixel(again, x, y);
                differing += std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}) > 1;
                unequal += b.r != c.r || b.g != c.g || b.b != c.b;
            }
        EXPECT_EQ(differing, 0) << s;
        EXPECT_EQ(unequal, 0) << s << ": drawn twice, it must not change";
        EXPECT_GT(FindInk(once).count, 300) << s;
    }
}

TEST_F(TextTest, TextAtA3DPointLandsAtItsScreenPoint) {
    mat4 fullview = Perspective(30, float(width) / height, .1f, 100) * Translate(0, 0, -5) * RotateY(20);
    vec3 p(.4f, -.3f, .2f);
    vec2 s = ScreenPoint(p, fullview, width, height);
    RenderText(p, fullview, vec3(0, 1, 1), 30, "H");
    Ink ink = FindInk(target.Read());
    ASSERT_GT(ink.count, 50);
    // H sits on the baseline, a small left bearing in from the anchor.
    EXPECT_NEAR(ink.y0, s.y, 1.5f);
    EXPECT_GE(ink.x0, s.x - 1);
    EXPECT_LE(ink.x0, s.x + 5);
    // Behind the eye nothing is drawn.
    Clear();
    RenderText(vec3(0, 0, 10), Perspective(30, 1, .1f, 100) * Translate(0, 0, -5), vec3(1, 1, 1), 30,
               "behind");
    EXPECT_EQ(FindInk(target.Read()).count, 0);
}

TEST_F(TextTest, NumberLabelsAPoint) {
    mat4 fullview = Perspective(30, float(width) / height, .1f, 100) * Translate(0, 0, -5);
    vec3 p(-.5f, .2f, 0);
    vec2 s = ScreenPoint(p, fullview, width, height);
    Number(p, fullview, 1234, vec3(1, 0, 0), 20);
    Ink ink = FindInk(target.Read());
    ASSERT_GT(ink.count, 30);
    EXPECT_NEAR(ink.y0, s.y, 1.5f);
    EXPECT_NEAR(ink.x1 - ink.x0, TextWidth("1234", 20), 4.f);
}

// Under a rotation by 90 degrees the string runs up the screen instead of across it.
TEST_F(TextTest, ArbitraryTransformRotatesTheText) {
    mat4 transform = ScreenMode(width, height) * Translate(200, 20, 0) * RotateZ(90);
    RenderText(transform, vec3(1, 1, 1), 24, "HHHHH");
    Ink ink = FindInk(target.Read());
    ASSERT_GT(ink.count, 100);
    float w = TextWidth("HHHHH", 24);
    EXPECT_GT(ink.y1 - ink.y0, w - 6);
    EXPECT_LT(ink.x1 - ink.x0, 24);
    EXPECT_LE(ink.x1, 201) << "the glyphs' tops point to -x";
    EXPECT_NEAR(ink.y0, 20, 4);
}

// Sec. 17.3: a warp bends the text along a curve, still in one draw call.
TEST_F(TextTest, WarpBendsTextAlongACurve) {
    Font &font = GetFont(20);
    TextStats before = GetTextStats();
    vec2 centre(width / 2.f, height / 2.f);
    const char *text = "text along an arc, text along an arc";
    float length = font.TextWidth(text, 20);
    auto arc = [&](vec2 t) {
        float angle = Radians(180 - t.x * 180 / length), radius = 60 + t.y;
        return vec3(centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle), 0);
    };
    font.Draw(text, ScreenMode(width, height), vec3(1, .5f, 0), 20, arc);
    EXPECT_EQ(GetTextStats().drawCalls, before.drawCalls + 1);
    Image image = target.Read();
    Ink ink = FindInk(image);
    ASSERT_GT(ink.count, 100);
    EXPECT_LT(ink.y0, centre.y + 10) << "the arc's ends come down to the centre's height";
    EXPECT_GT(ink.y1, centre.y + 60);
    // Nothing near the centre of the arc.
    for (int y = int(centre.y) - 20; y < int(centre.y) + 20; y++)
        for (int x = int(centre.x) - 20; x < int(centre.x) + 20; x++) ASSERT_LT(Pixel(image, x, y).r, 40);
}

TEST_F(TextTest, MissingOrBadFontIsNamedAndTheDefaultDraws) {
    std::string error;
    EXPECT_FALSE(SetCharacterSet("/nonexistent/fonts/Nothing.ttf", 24, &error));
    EXPECT_NE(error.find("/nonexistent/fonts/Nothing.ttf"), std::string::npos) << error;
    EXPECT_NE(error.find("default"), std::string::npos) << error;
    RenderText(20, 40, vec3(1, 1, 1), 24, "still drawn");
    EXPECT_GT(FindInk(target.Read()).count, 100);
    EXPECT_EQ(GetFont(24).File(), DefaultFontFile());

    std::string bad = testing::TempDir() + "abinitio_not_a_font.ttf";
    { std::ofstream(bad, std::ios::binary) << "this is not a TrueType file at all"; }
    Font font;
    EXPECT_FALSE(font.Load(bad, 20, &error));
    EXPECT_NE(error.find(bad), std::string::npos) << error;
    EXPECT_TRUE(font.Loaded()) << "the default font stands in";
    EXPECT_GT(font.TextWidth("x", 20), 0);
    std::remove(bad.c_str());
    EXPECT_TRUE(SetCharacterSet("", 32, &error)) << error;
}

TEST_F(TextTest, CharactersAbove127DoNotCrash) {
    std::string all;
    for (int c = 1; c < 256; c++) all += char(c);
    float w = TextWidth(all, 16);
    EXPECT_GT(w, 0);
    RenderText(5, 20, vec3(1, 1, 1), 16, "%s", all.c_str());
    // Latin-1 bytes and UTF-8 for the same letter draw the same glyph; the euro sign (not Latin-1) is '?'.
    EXPECT_EQ(TextWidth("caf\xe9", 20), TextWidth("caf\xc3\xa9", 20));
    EXPECT_EQ(TextWidth("\xe2\x82\xac", 20), TextWidth("?", 20));
    EXPECT_GT(TextWidth("\xe9", 20), 0);
    RenderText(5, 60, vec3(1, 1, 1), 20, "caf\xe9 na\xefve \xa9 \xb1 \xe2\x82\xac \xc3");
    EXPECT_GT(FindInk(target.Read()).count, 100);
}

TEST_F(TextTest, DrawingRestoresGLState) {
    const char *vertex = "#version 410 core\nvoid main() { gl_Position = vec4(0, 0, 0, 1); }\n";
    const char *pixel = "#version 410 core\nout vec4 pColor;\nvoid main() { pColor = vec4(1); }\n";
    Program mine(LinkProgramViaCode(&vertex, &pixel));
    ASSERT_TRUE(mine);
    glUseProgram(mine);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glActiveTexture(GL_TEXTURE2);
    RenderText(10, 10, vec3(1, 1, 1), 20, "state");
    RenderText(ScreenMode(width, height), vec3(1, 1, 1), 20, "state");
    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
    EXPECT_FALSE(glIsEnabled(GL_BLEND));
    GLint unit = 0, program = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    EXPECT_EQ(unit, GL_TEXTURE2);
    EXPECT_EQ(GLuint(program), mine.Id());
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    // A program deleted while current goes when text replaces it: restoring it must not be a GL error.
    mine.Reset();
    RenderText(10, 40, vec3(1, 1, 1), 20, "after a deleted program");
}

// A pixel unpack buffer the caller left bound would make the texel pointers offsets into it (an
// error here, the buffer being too small): the atlas and a composed string's texture are uploaded
// with none bound, and the caller's is bound again after.
TEST_F(TextTest, ACallersPixelUnpackBufferIsNeitherReadNorUnbound) {
    {
        CallersPixelBuffer unpack(GL_PIXEL_UNPACK_BUFFER);
        TextStats before = GetTextStats();
        GetFont(41).Draw("unpack 41", ScreenMode(width, height) * Translate(20, 60, 0), vec3(1, 1, 1), 41);
        EXPECT_EQ(GetTextStats().atlasesBuilt, before.atlasesBuilt + 1) << "a size not drawn before";
        EXPECT_EQ(GetTextStats().stringsComposed, before.stringsComposed + 1) << "at whole pixels";
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        EXPECT_TRUE(unpack.StillBound());
    }
    EXPECT_GT(FindInk(target.Read()).count, 300);
}

// GL objects are not shared between contexts: each context gets its own atlases and program.
TEST(Text, EachContextHasItsOwnFonts) {
    std::string why;
    if (!ProfileAvailable(Profile::Compatibility, &why)) GTEST_SKIP() << why;
    for (Profile profile : {Profile::Core, Profile::Compatibility, Profile::Core}) {
        std::string error;
        ASSERT_TRUE(MakeHeadlessContextCurrent(profile, &error)) << error;
        EnableDebugOutput();
        ResetGLErrorCount();
        RenderTarget target;
        ASSERT_TRUE(target.Create(120, 40, 0, &error)) << error;
        glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
        glViewport(0, 0, 120, 40);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        RenderText(4, 10, vec3(1, 1, 1), 20, "context");
        EXPECT_GT(FindInk(target.Read()).count, 50) << (profile == Profile::Core ? "core" : "compatibility");
        EXPECT_EQ(GLErrorCount(), 0);
    }
}

// Writes a sample sheet (sizes, Latin-1, rotated and monospace text) for a person to look at.
TEST_F(TextTest, WritesASampleSheet) {
    const int w = 640, h = 400;
    Clear(w, h);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    float y = h - 16;
    for (float size : {9.f, 12.f, 16.f, 24.f, 36.f, 54.f}) {
        y -= size * 1.2f;
        RenderText(10, y, vec3(0, 0, 0), size, "%g px: The quick brown fox jumps", size);
    }
    RenderText(10, y - 30, vec3(.1f, .3f, .8f), 20,
               "Latin-1: caf\xc3\xa9 na\xc3\xafve \xc2\xa9 \xc2\xb1 \xc3\x9f \xc3\x85ngstr\xc3\xb6m");
    RenderText(ScreenMode(w, h) * Translate(420, 30, 0) * RotateZ(30), vec3(.8f, .1f, .1f), 22,
               "rotated 30 degrees");
    std::string error;
    ASSERT_TRUE(SetCharacterSet(MonospaceFontFile(), 18, &error)) << error;
    RenderText(10, 20, vec3(0, .5f, 0), 18, "Monospace: iiii WWWW 0123456789");
    EXPECT_TRUE(SetCharacterSet("", 32, &error)) << error;
    Image image = target.Read();
    std::string path = OutputDir() + "/text_sample.png";
    EXPECT_TRUE(WritePNG(path, image, &error)) << error;
    // The small sizes magnified 4x (nearest), to judge their hinting and antialiasing by eye.
    Image zoom(4 * 200, 4 * 60);
    for (int y = 0; y < zoom.height; y++)
        for (int x = 0; x < zoom.width; x++) std::copy_n(image.At(x / 4, h - 60 + y / 4), 4, zoom.At(x, y));
    EXPECT_TRUE(WritePNG(OutputDir() + "/text_sample_zoom.png", zoom, &error)) << error;
    EXPECT_LT(FindInk(image, 250).count, w * h) << "something dark was drawn";
}

}  // namespace
}  // namespace abinitio::test

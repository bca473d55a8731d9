// Draw (sec. 11.3, 11.5, ch. 16) and Magnifier (sec. 11.4) against a real core-profile context:
// disks are round at any size, wide lines have their width and soft edges, quads fill or outline,
// arrows put their heads where they belong, opacity blends, the depth test is honoured and the
// caller's bindings survive. Each runs single-sampled and 4x multisampled, with zero GL errors.
#include "abinitio/Draw.h"

#include <gtest/gtest.h>

#include <cmath>

#include "Harness.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Magnifier.h"

namespace abinitio::test {
namespace {

// Renders into an offscreen target of the parameter's sample count, in ScreenMode by default.
class DrawTest : public testing::TestWithParam<int> {
protected:
    void SetUp() override { ASSERT_TRUE(CleanCoreContext()); }
    void TearDown() override {
        EXPECT_EQ(GLErrorCount(), 0) << "GL errors";
        glDisable(GL_DEPTH_TEST);
        glClearColor(0, 0, 0, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    // A fresh w x h target cleared to background, bound, with Draw in pixel mode.
    void Begin(int w, int h, vec3 background = vec3(0, 0, 0)) {
        std::string error;
        ASSERT_TRUE(target.Create(w, h, GetParam(), &error)) << error;
        width = w, height = h;
        glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
        glViewport(0, 0, w, h);
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(ScreenMode(w, h), w, h);
    }
    // Reads the picture back and saves it for a person to look at.
    Image Finish(const std::string &name) {
        Image image = target.Read();
        WritePNG(OutputDir() + "/draw-" + name + "-" + std::to_string(GetParam()) + "x.png", image);
        glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
        return image;
    }
    RenderTarget target;
    int width = 0, height = 0;
};

// Red channel as coverage 0..1 of a white-on-black picture.
float Coverage(const Image &image, int x, int y) { return image.At(x, y)[0] / 255.f; }

// A white disk of each diameter: solid inside radius-1, black outside radius+1, soft in between,
// and its area that of the circle — including sizes beyond glPointSize limits (llvmpipe's is 255).
TEST_P(DrawTest, DiskIsRoundAtAnySize) {
    for (float diameter : {6.f, 20.f, 57.f, 100.f, 300.f}) {
        Begin(320, 320);
        vec2 c(160.3f, 159.6f);
        Disk(c, diameter, vec3(1, 1, 1));
        Image image = Finish("disk" + std::to_string(int(diameter)));
        float r = diameter / 2, area = 0;
        int inside = 0, outside = 0, edge = 0, badInside = 0, badOutside = 0;
        for (int y = 0; y < 320; y++)
            for (int x = 0; x < 320; x++) {
                float d = length(vec2(x + .5f, y + .5f) - c), a = Coverage(image, x, y);
                area += a;
                if (d < r - 1)
                    inside++, badInside += a < .99f;
                else if (d > r + 1)
                    outside++, badOutside += a > .01f;
                else
                    edge += a > .05f && a < .95f;
            }
        EXPECT_GT(inside, 0);
        EXPECT_EQ(badInside, 0) << "diameter " << diameter << ": holes inside";
        EXPECT_EQ(badOutside, 0) << "diameter " << diameter << ": colour outside";
        EXPECT_GT(edge, int(diameter)) << "diameter " << diameter << ": no anti-aliased edge";
        EXPECT_NEAR(area, Pi * r * r, Pi * r * r * .02f + 2) << "diameter " << diameter;
    }
}

// The book's UseDrawShader(view), with no size ever given, measures pixels in GL_VIEWPORT's size.
TEST_P(DrawTest, BookFormUsesTheGLViewport) {
    Begin(120, 60);
    ReleaseDrawResources();  // a Drawer that was never told a size
    glViewport(0, 0, 120, 60);
    UseDrawShader(ScreenMode());
    EXPECT_EQ(GetDrawView(), ScreenMode(120, 60));
    Disk(vec2(60, 30), 20, vec3(1, 1, 1));
    Image image = Finish("book-form");
    float area = 0;
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 120; x++) area += Coverage(image, x, y);
    EXPECT_NEAR(area, Pi * 100, 4) << "round and 20 px across, not stretched";
    ReleaseDrawResources();
}

// A ring is coloured at its rim and empty in the middle.
TEST_P(DrawTest, RingIsHollow) {
    Begin(100, 100);
    Disk(vec2(50, 50), 40, vec3(1, 1, 1), 1, true);
    Image image = Finish("ring");
    EXPECT_LT(Coverage(image, 50, 50), .01f);
    EXPECT_LT(Coverage(image, 60, 50), .01f);
    EXPECT_GT(Coverage(image, 50 + 18, 50), .99f) << "rim (ring width 5 px)";
    EXPECT_LT(Coverage(image, 50 + 22, 50), .01f);
}

// A 3-D disk is centred on ScreenPoint of its position.
TEST_P(DrawTest, DiskIn3DIsCentredOnItsScreenPoint) {
    Begin(200, 200);
    Camera camera(200, 200, vec3(20, 30, 0), vec3(0, 0, -4));
    vec3 p(.3f, .2f, -.1f);
    UseDrawShader(camera.fullview);
    Disk(p, 16, vec3(1, 1, 1));
    Image image = Finish("disk3d");
    vec2 s = ScreenPoint(p, camera.fullview, 200, 200);
    vec2 centroid;
    float total = 0;
    for (int y = 0; y < 200; y++)
        for (int x = 0; x < 200; x++) {
            float a = Coverage(image, x, y);
            centroid += vec2(x + .5f, y + .5f) * a;
            total += a;
        }
    ASSERT_GT(total, 100);
    EXPECT_LT(length(centroid / total - s), .05f) << centroid / total << " vs " << s;
}

// A 7 px line: coverage summed across it is 7 (and 7*sqrt2 down a 45-degree one), soft edges, round caps.
TEST_P(DrawTest, WideLineHasItsWidthAndSoftEdges) {
    Begin(200, 200);
    Line(vec2(30, 60.3f), vec2(170, 60.3f), 7, vec3(1, 1, 1));
    Line(vec2(30, 100), vec2(120, 190), 7, vec3(1, 1, 1));
    Image image = Finish("line7");
    float across = 0;
    int soft = 0;
    for (int y = 40; y < 80; y++) {
        float a = Coverage(image, 100, y);
        across += a;
        soft += a > .05f && a < .95f;
    }
    EXPECT_NEAR(across, 7, .1f);
    EXPECT_EQ(soft, 2) << "one partly covered pixel on each edge";
    EXPECT_GT(Coverage(image, 100, 60), .99f);
    EXPECT_LT(Coverage(image, 100, 65), .01f);
    // Round caps: 3 px past the end on the axis is covered, the corner of a square cap is not.
    EXPECT_GT(Coverage(image, 172, 60), .99f);
    EXPECT_LT(Coverage(image, 172, 63), .2f);
    EXPECT_LT(Coverage(image, 175, 60), .01f);
    float diagonal = 0;
    for (int y = 100; y < 190; y++) diagonal += Coverage(image, 75, y);
    EXPECT_NEAR(diagonal, 7 * std::sqrt(2.f), .15f);
}

// Width 1 works too (glLineWidth would be the only way in the original).
TEST_P(DrawTest, ThinLineIsOnePixel) {
    Begin(100, 100);
    Line(vec2(10, 50.5f), vec2(90, 50.5f), 1, vec3(1, 1, 1));
    Image image = Finish("line1");
    float across = 0;
    for (int y = 40; y < 60; y++) across += Coverage(image, 50, y);
    EXPECT_NEAR(across, 1, .05f);
    EXPECT_GT(Coverage(image, 50, 50), .99f);
}

// Two colours blend along the line.
TEST_P(DrawTest, LineColoursInterpolate) {
    Begin(200, 40);
    Line(vec2(10, 20), vec2(190, 20), 9, vec3(1, 0, 0), vec3(0, 1, 0));
    Image image = Finish("line-colours");
    EXPECT_TRUE(Near(Pixel(image, 12, 20), 250, 4, 0, 10));
    EXPECT_TRUE(Near(Pixel(image, 100, 20), 128, 128, 0, 8));
    EXPECT_TRUE(Near(Pixel(image, 188, 20), 4, 250, 0, 10));
}

// A line strip passes through its points and joins them without gaps.
TEST_P(DrawTest, LineStripJoinsSegments) {
    Begin(100, 100);
    LineStrip(std::vector<vec2>{{10, 10}, {50, 90}, {90, 10}}, vec3(1, 1, 1), 1, 5);
    Image image = Finish("linestrip");
    EXPECT_GT(Coverage(image, 50, 89), .99f) << "the joint";
    EXPECT_GT(Coverage(image, 30, 50), .99f);
    EXPECT_GT(Coverage(image, 70, 50), .99f);
    EXPECT_LT(Coverage(image, 50, 50), .01f);
}

// Solid quads fill exactly their square; outlines are one pixel wide with an empty middle.
TEST_P(DrawTest, QuadFillsOrOutlines) {
    Begin(200, 100);
    Quad(vec2(20, 20), vec2(80, 20), vec2(80, 80), vec2(20, 80), true, vec3(1, 1, 1));
    Quad(120.f, 20.5f, 180.f, 80.5f, false, vec3(1, 1, 1));
    Image image = Finish("quad");
    int wrong = 0;
    for (int y = 0; y < 100; y++)
        for (int x = 0; x < 100; x++) {
            bool in = x >= 20 && x < 80 && y >= 20 && y < 80;
            wrong += in ? Coverage(image, x, y) < .99f : Coverage(image, x, y) > .01f;
        }
    EXPECT_EQ(wrong, 0) << "solid quad not exactly its pixels";
    EXPECT_LT(Coverage(image, 150, 50), .01f) << "outline is hollow";
    float across = 0;
    for (int y = 60; y < 100; y++) across += Coverage(image, 150, y);
    EXPECT_NEAR(across, 1, .05f) << "outline is 1 px wide";
    EXPECT_GT(Coverage(image, 150, 80), .99f);
    EXPECT_GT(Coverage(image, 120, 50) + Coverage(image, 119, 50), .99f) << "left side";
}

// A triangle interpolates its corner colours; a Triangle's pixels match what it covers.
TEST_P(DrawTest, TriangleInterpolatesColours) {
    Begin(100, 100);
    Triangle(vec3(10, 10, 0), vec3(90, 10, 0), vec3(50, 90, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1));
    Image image = Finish("triangle");
    Rgb c = Pixel(image, 50, 36);
    EXPECT_TRUE(Near(c, 85, 85, 85, 12)) << c.r << " " << c.g << " " << c.b;
    EXPECT_TRUE(Near(Pixel(image, 12, 11), 245, 8, 0, 12));
    EXPECT_TRUE(Near(Pixel(image, 5, 50), 0, 0, 0, 0)) << "outside";
}

// 50% red over blue is purple, for quads, disks and lines.
TEST_P(DrawTest, OpacityBlends) {
    Begin(120, 40, vec3(0, 0, 1));
    Quad(5.f, 5.f, 35.f, 35.f, true, vec3(1, 0, 0), .5f);
    Disk(vec2(60, 20), 30, vec3(1, 0, 0), .5f);
    Line(vec2(90, 20), vec2(110, 20), 15, vec3(1, 0, 0), .5f);
    Image image = Finish("opacity");
    for (int x : {20, 60, 100}) {
        Rgb p = Pixel(image, x, 20);
        EXPECT_TRUE(Near(p, 128, 0, 127, 2)) << "x " << x << ": " << p.r << " " << p.g << " " << p.b;
    }
    EXPECT_TRUE(Near(Pixel(image, 60, 37), 0, 0, 255, 0)) << "outside the disk stays blue";
}

// The head's barbs end headSize back and headSize/2 to the side of the head; nothing beyond the tip.
TEST_P(DrawTest, ArrowHeadIsAtTheHead) {
    Begin(200, 200);
    Arrow(vec2(40, 100.5f), vec2(160, 100.5f), vec3(1, 1, 1), 3, 20);
    Image image = Finish("arrow");
    EXPECT_GT(Coverage(image, 100, 100), .99f) << "shaft";
    EXPECT_GT(Coverage(image, 150, 105), .99f) << "upper barb midpoint";
    EXPECT_GT(Coverage(image, 150, 95), .99f) << "lower barb midpoint";
    EXPECT_GT(Coverage(image, 140, 110), .5f) << "upper barb end";
    EXPECT_GT(Coverage(image, 140, 90), .5f) << "lower barb end";
    EXPECT_LT(Coverage(image, 150, 112), .01f);
    EXPECT_LT(Coverage(image, 132, 100 + 12), .01f) << "barbs stop at headSize";
    EXPECT_LT(Coverage(image, 165, 100), .01f) << "nothing past the tip";
    EXPECT_LT(Coverage(image, 60, 106), .01f) << "no head at the base";
}

// ArrowV: the tip is at ScreenPoint(base+v) and the head is headSize pixels whatever the depth.
TEST_P(DrawTest, ArrowVHeadIsFlatAtTheProjectedTip) {
    Begin(256, 256);
    Camera camera(256, 256, vec3(15, -25, 0), vec3(0, 0, -5));
    vec3 base(-.6f, -.4f, .3f), v(1.1f, .9f, -.8f);
    glEnable(GL_DEPTH_TEST);
    ArrowV(base, v, camera.modelview, camera.persp, vec3(1, 1, 1), 3, 24);
    glDisable(GL_DEPTH_TEST);
    EXPECT_EQ(GetDrawView(), ScreenMode(256, 256)) << "ArrowV restores the view";
    Image image = Finish("arrowv");
    vec2 tip = ScreenPoint(base + v, camera.fullview, 256, 256),
         sBase = ScreenPoint(base, camera.fullview, 256, 256);
    vec2 u = normalize(tip - sBase), n(-u.y, u.x);
    auto at = [&](vec2 p) { return Coverage(image, int(p.x), int(p.y)); };
    EXPECT_GT(at(tip - u), .99f) << "tip at " << tip;
    EXPECT_LT(at(tip + 4.f * u), .01f) << "nothing past the tip";
    EXPECT_GT(at(tip - 12.f * u + 6.f * n), .99f) << "barb midpoint";
    EXPECT_GT(at(tip - 12.f * u - 6.f * n), .99f) << "barb midpoint";
    EXPECT_GT(at(tip - 23.f * u + 11.5f * n), .4f) << "barb end, 24 px back";
    EXPECT_LT(at(tip - 30.f * u + 15.f * n), .01f) << "barb is no longer than headSize";
    EXPECT_GT(at(lerp(sBase, tip, .5f)), .99f) << "shaft";
}

// With the depth test on, lines and disks behind a nearer triangle are hidden; with it off, drawn.
TEST_P(DrawTest, DepthTestIsHonoured) {
    Begin(100, 100);
    mat4 view = Perspective(60, 1, .1f, 10) * Translate(0, 0, -3);
    glEnable(GL_DEPTH_TEST);
    UseDrawShader(view);
    Triangle(vec3(-2, -2, 0), vec3(2, -2, 0), vec3(0, 2, 0), vec3(0, 0, 1));
    Line(vec3(-1, 0, -1), vec3(1, 0, -1), 5, vec3(1, 0, 0));  // behind the triangle
    Disk(vec3(0, .5f, -1), 10, vec3(1, 0, 0));                // behind
    Disk(vec3(.3f, -.5f, 1), 10, vec3(0, 1, 0));              // in front
    glDisable(GL_DEPTH_TEST);
    Line(vec3(0, -1, -1), vec3(0, -.7f, -1), 5, vec3(1, 1, 0));  // behind, but depth test off
    Image image = Finish("depth");
    vec2 line = ScreenPoint(vec3(-.5f, 0, -1), view, 100, 100),
         disk = ScreenPoint(vec3(0, .5f, -1), view, 100, 100);
    vec2 front = ScreenPoint(vec3(.3f, -.5f, 1), view, 100, 100),
         top = ScreenPoint(vec3(0, -.85f, -1), view, 100, 100);
    EXPECT_TRUE(Near(Pixel(image, int(line.x), int(line.y)), 0, 0, 255, 0)) << "hidden line";
    EXPECT_TRUE(Near(Pixel(image, int(disk.x), int(disk.y)), 0, 0, 255, 0)) << "hidden disk";
    EXPECT_TRUE(Near(Pixel(image, int(front.x), int(front.y)), 0, 255, 0, 0)) << "disk in front";
    EXPECT_TRUE(Near(Pixel(image, int(top.x), int(top.y)), 255, 255, 0, 0)) << "depth test off";
}

// A line crossing the eye plane is clipped at the near plane instead of vanishing or smearing.
TEST_P(DrawTest, LineThroughTheEyePlaneIsClipped) {
    Begin(100, 100);
    mat4 view = Perspective(60, 1, .1f, 10);
    UseDrawShader(view);
    Line(vec3(.2f, -.2f, -2), vec3(.2f, -.2f, 2), 3, vec3(1, 1, 1));  // from in front to behind the eye
    Image image = Finish("near-clip");
    vec2 far = ScreenPoint(vec3(.2f, -.2f, -2), view, 100, 100);
    EXPECT_GT(Coverage(image, int(far.x), int(far.y)), .9f);
    EXPECT_LT(Coverage(image, 10, 90), .01f) << "no smear across the picture";
}

// Draw leaves the caller's program, vertex array, buffer and blend state as it found them.
TEST_P(DrawTest, CallerBindingsSurvive) {
    Begin(50, 50);
    const char *vs = "#version 410 core\nvoid main() { gl_Position = vec4(0, 0, 0, 1); }\n";
    const char *ps = "#version 410 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n";
    Program program(LinkProgramViaCode(&vs, &ps));
    VertexArray vao;
    vao.Create();
    Buffer buffer;
    buffer.Create(GL_ARRAY_BUFFER, nullptr, 16);
    glUseProgram(program);
    glDisable(GL_BLEND);
    ReleaseDrawResources();  // so the first Disk also builds the Drawer's objects
    Disk(vec2(25, 25), 10, vec3(1, 1, 1));
    Line(vec2(5, 5), vec2(45, 5), 3, vec3(1, 1, 1));
    Quad(5.f, 30.f, 20.f, 45.f, true, vec3(1, 1, 1));
    GLint p = 0, v = 0, b = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &p);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &v);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &b);
    EXPECT_EQ(GLuint(p), program.Id());
    EXPECT_EQ(GLuint(v), vao.Id());
    EXPECT_EQ(GLuint(b), buffer.Id());
    EXPECT_FALSE(glIsEnabled(GL_BLEND));
    glUseProgram(0);
    glBindVertexArray(0);
}

// The magnifier shows each source pixel as a blockSize square, from single- or multi-sampled targets.
TEST_P(DrawTest, MagnifierShowsPixelsAsBlocks) {
    Begin(200, 200);
    // A 4x4 pattern of distinct single pixels at (20..23, 30..33), painted with scissored clears.
    glEnable(GL_SCISSOR_TEST);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            glScissor(20 + i, 30 + j, 1, 1);
            glClearColor(i / 3.f, j / 3.f, (i + j) % 2, 1);
            glClear(GL_COLOR_BUFFER_BIT);
        }
    glDisable(GL_SCISSOR_TEST);
    Magnifier mag(22, 32, 80, 80, 20);  // 4x4 source pixels centred on (22, 32): corner (20, 30)
    EXPECT_EQ(mag.SourceCorner(), int2(20, 30));
    EXPECT_TRUE(mag.Hit(21, 31));
    EXPECT_FALSE(mag.Hit(25, 31));
    if (GetParam() > 0) glBindFramebuffer(GL_READ_FRAMEBUFFER, target.DrawFramebuffer());
    mag.Display(int2(100, 100), 200, 200);
    Image image = Finish("magnifier");
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            Rgb want = {int(std::lround(i / 3.f * 255)), int(std::lround(j / 3.f * 255)), (i + j) % 2 * 255};
            for (vec2 corner : {vec2(1, 1), vec2(10, 10), vec2(18, 18)}) {
                Rgb got = Pixel(image, 100 + 20 * i + int(corner.x), 100 + 20 * j + int(corner.y));
                EXPECT_TRUE(Near(got, want.r, want.g, want.b, 2))
                    << "block " << i << "," << j << ": " << got.r << " " << got.g << " " << got.b;
            }
        }
    EXPECT_TRUE(Near(Pixel(image, 100 - 1, 150), 255, 255, 255, 2)) << "display frame";
    EXPECT_TRUE(Near(Pixel(image, 19, 31), 255, 255, 0, 2)) << "source window outline";
    EXPECT_TRUE(Near(Pixel(image, 20, 30), 0, 0, 0, 2)) << "outline outside the source pixels";
    mag.Down(21, 31);
    mag.Drag(31, 41);
    EXPECT_EQ(mag.srcLoc, int2(32, 42));
}

// The magnifier's window beyond the framebuffer shows grey, not garbage or an error.
TEST_P(DrawTest, MagnifierAtTheEdge) {
    Begin(100, 100, vec3(1, 0, 0));
    Magnifier mag(int2(0, 0), int2(40, 40), 10);  // corner (-2, -2): a quarter outside
    mag.Display(int2(50, 50), 100, 100, false);
    Image image = Finish("magnifier-edge");
    EXPECT_TRUE(Near(Pixel(image, 55, 55), 38, 38, 38, 2)) << "outside the framebuffer";
    EXPECT_TRUE(Near(Pixel(image, 85, 85), 255, 0, 0, 2)) << "inside";
}

// Every primitive in one picture, for a person to look at.
TEST_P(DrawTest, Gallery) {
    Begin(400, 300, vec3(.1f, .1f, .15f));
    Camera camera(400, 300, vec3(20, -30, 0), vec3(0, 0, -5));
    glEnable(GL_DEPTH_TEST);
    UseDrawShader(camera.fullview);
    Quad(vec3(-1, -1, 0), vec3(1, -1, 0), vec3(1, 1, 0), vec3(-1, 1, 0), true, vec3(.3f, .3f, .5f));
    ArrowV(vec3(0, 0, 0), vec3(0, 0, 1.2f), camera.modelview, camera.persp, vec3(1, .5f, 0), 3, 16);
    ArrowV(vec3(0, 0, 0), vec3(1.2f, 0, 0), camera.modelview, camera.persp, vec3(1, 0, 0), 3, 16);
    ArrowV(vec3(0, 0, 0), vec3(0, 1.2f, 0), camera.modelview, camera.persp, vec3(0, 1, 0), 3, 16);
    Disk(vec3(1.7f, 1.1f, 1.3f), 12, vec3(1, 0, 0));
    LineStrip(std::vector<vec3>{{-1, -1, .5f}, {-.5f, 0, 1}, {0, -1, .5f}, {.5f, 0, 1}}, vec3(0, 1, 1), 1, 4);
    glDisable(GL_DEPTH_TEST);
    UseDrawShader(ScreenMode(400, 300));
    for (int i = 0; i < 6; i++) Disk(vec2(20 + i * 30.f, 280), 4 + i * 4.f, vec3(1, 1, 0), 1, i % 2 == 1);
    for (int i = 0; i < 5; i++)
        Line(vec2(10, 20 + i * 12.f), vec2(120, 40 + i * 12.f), 1 + i * 2.f, vec3(1), vec3(0, .6f, 1));
    Arrow(vec2(250, 30), vec2(380, 80), vec3(1, 1, 1), 2, 14);
    Triangle(vec3(300, 150, 0), vec3(390, 150, 0), vec3(345, 230, 0), vec3(1, 0, 0), vec3(0, 1, 0),
             vec3(0, 0, 1), .7f);
    Disk(vec2(330, 200), 60, vec3(1, 1, 1), .4f);
    Quad(240.f, 100.f, 290.f, 140.f, false, vec3(1, .5f, .5f), 1, 3);
    Magnifier mag(int2(95, 48), int2(100, 100), 10);
    mag.Display(int2(140, 150), 400, 300);
    Finish("gallery");
}

// Each context gets its own Drawer (GL names do not cross contexts); releasing one rebuilds it on next use.
TEST(DrawContexts, EachContextHasItsOwnDrawer) {
    std::string why;
    if (!ProfileAvailable(Profile::Compatibility, &why)) GTEST_SKIP() << why;
    auto drawDisk = [](const char *name) {
        std::string error;
        RenderTarget target;
        EXPECT_TRUE(target.Create(40, 40, 0, &error)) << error;
        glBindFramebuffer(GL_FRAMEBUFFER, target.DrawFramebuffer());
        glViewport(0, 0, 40, 40);
        UseDrawShader(ScreenMode(40, 40), 40, 40);
        Disk(vec2(20, 20), 20, vec3(1, 1, 1));
        Image image = target.Read();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        EXPECT_GT(Coverage(image, 20, 20), .99f) << name;
    };
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    EnableDebugOutput();
    ResetGLErrorCount();
    drawDisk("core");
    Drawer *core = &CurrentDrawer();
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Compatibility, &error)) << error;
    EnableDebugOutput();
    drawDisk("compatibility");
    EXPECT_NE(&CurrentDrawer(), core);
    ReleaseDrawResources();
    drawDisk("compatibility, rebuilt after release");
    ReleaseDrawResources();
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    EXPECT_EQ(&CurrentDrawer(), core);
    drawDisk("core again");
    EXPECT_EQ(GLErrorCount(), 0);
}

INSTANTIATE_TEST_SUITE_P(Draw, DrawTest, testing::Values(0, 4), [](const testing::TestParamInfo<int> &info) {
    return std::to_string(info.param) + "x";
});

}  // namespace
}  // namespace abinitio::test

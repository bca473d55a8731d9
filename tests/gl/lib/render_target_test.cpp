// RenderTarget: a multisampled target resolves edges into blends a single-sampled one never has,
// the picture reads back bottom row first and exactly, depth works when asked for, a second Create
// replaces the target at its new size, sizes outside 1..GL_MAX_RENDERBUFFER_SIZE are refused with a
// message, too many sub-pixels are clamped, and the caller's framebuffer bindings survive a Create
// and a Read.
#include <string>

#include "../Harness.h"
#include "abinitio/RenderTarget.h"

namespace abinitio::test {
namespace {

// One triangle from gl_VertexID over the lower-right half of the viewport (the diagonal slants),
// at depth z, in colour.
const char *triangleVertex = R"(
    #version 410 core
    uniform float z;
    void main() {
        vec2 corners[3] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1));
        gl_Position = vec4(corners[gl_VertexID], z, 1);
    })";
const char *trianglePixel = R"(
    #version 410 core
    uniform vec3 color;
    out vec4 pColor;
    void main() { pColor = vec4(color, 1); })";

class RenderTargetTest : public testing::Test {
protected:
    void SetUp() override {
        std::string error;
        ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
        program.Reset(LinkProgramViaCode(&triangleVertex, &trianglePixel));
        ASSERT_TRUE(program);
        vao.Create();
        while (glGetError() != GL_NO_ERROR) {
        }
    }
    void TearDown() override {
        glBindVertexArray(0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    }
    // Draws the triangle into the bound framebuffer.
    void Triangle(vec3 color, float z = 0) {
        glUseProgram(program);
        SetUniform(program, "color", color);
        SetUniform(program, "z", z);
        vao.Bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    // Pixels that are neither background (black) nor the triangle's red: partly covered.
    static int Blended(const Image &image) {
        int n = 0;
        for (int y = 0; y < image.height; y++)
            for (int x = 0; x < image.width; x++) {
                Rgb p = Pixel(image, x, y);
                if (!Near(p, 0, 0, 0, 2) && !Near(p, 255, 0, 0, 2)) n++;
            }
        return n;
    }
    Program program;
    VertexArray vao;
};

TEST_F(RenderTargetTest, MultisampledResolveBlendsEdges) {
    std::string error;
    RenderTarget single, multi;
    ASSERT_TRUE(single.Create(32, 32, 0, &error)) << error;
    ASSERT_TRUE(multi.Create(32, 32, 4, &error)) << error;
    EXPECT_EQ(single.Samples(), 0);
    EXPECT_GE(multi.Samples(), 2) << "asked for 4 sub-pixels, got a single-sampled target";
    for (RenderTarget *t : {&single, &multi}) {
        t->Bind();
        Triangle(vec3(1, 0, 0));
    }
    Image a = single.Read(), b = multi.Read();
    EXPECT_EQ(Blended(a), 0) << "a single-sampled edge is triangle or background, nothing between";
    EXPECT_GT(Blended(b), 20) << "the resolved multisampled diagonal has no blended pixels";
    // the resolve also feeds the colour texture, which a demo samples
    multi.Resolve();
    EXPECT_NE(multi.ColorTexture(), 0u);
}

TEST_F(RenderTargetTest, ReadsBackBottomRowFirstFromAClearedStart) {
    std::string error;
    RenderTarget target;
    ASSERT_TRUE(target.Create(6, 4, 0, &error)) << error;
    Image fresh = target.Read();
    ASSERT_EQ(fresh.width, 6);
    ASSERT_EQ(fresh.height, 4);
    EXPECT_TRUE(Near(Pixel(fresh, 3, 2), 0, 0, 0, 0)) << "a new target starts opaque black";
    EXPECT_EQ(fresh.At(3, 2)[3], 255);
    // green only in the bottom row
    target.Bind();
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 6, 1);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    Image image = target.Read();
    for (int x = 0; x < 6; x++) {
        EXPECT_TRUE(Near(Pixel(image, x, 0), 0, 255, 0, 0)) << "x " << x;
        EXPECT_TRUE(Near(Pixel(image, x, 3), 0, 0, 0, 0)) << "x " << x;
    }
}

TEST_F(RenderTargetTest, DepthHidesFartherOnlyWhenAskedFor) {
    std::string error;
    RenderTarget withDepth, without;
    ASSERT_TRUE(withDepth.Create(16, 16, 0, &error)) << error;
    ASSERT_TRUE(without.Create(16, 16, 0, &error, false)) << error;
    glEnable(GL_DEPTH_TEST);
    for (RenderTarget *t : {&withDepth, &without}) {
        t->Bind();
        Triangle(vec3(0, 1, 0), -.5f);  // near first
        Triangle(vec3(1, 0, 0), .5f);   // then far
    }
    glDisable(GL_DEPTH_TEST);
    EXPECT_TRUE(Near(Pixel(withDepth.Read(), 12, 3), 0, 255, 0, 0)) << "the farther triangle was not hidden";
    EXPECT_TRUE(Near(Pixel(without.Read(), 12, 3), 255, 0, 0, 0)) << "no depth buffer, yet depth tested";
}

TEST_F(RenderTargetTest, CreateAgainResizes) {
    std::string error;
    RenderTarget target;
    ASSERT_TRUE(target.Create(8, 8, 4, &error)) << error;
    ASSERT_TRUE(target.Create(20, 5, 0, &error)) << error;
    EXPECT_EQ(target.Width(), 20);
    EXPECT_EQ(target.Height(), 5);
    EXPECT_EQ(target.Samples(), 0);
    target.Bind();
    Triangle(vec3(1, 0, 0));
    Image image = target.Read();
    ASSERT_EQ(image.width, 20);
    ASSERT_EQ(image.height, 5);
    EXPECT_TRUE(Near(Pixel(image, 19, 0), 255, 0, 0, 0)) << "the viewport does not cover the new size";
    EXPECT_TRUE(Near(Pixel(image, 0, 4), 0, 0, 0, 0));
}

TEST_F(RenderTargetTest, RefusesSizesOutsideTheLimitWithAMessage) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    RenderTarget target;
    std::string error;
    EXPECT_FALSE(target.Create(0, 10, 0, &error));
    EXPECT_NE(error.find("render target"), std::string::npos) << error;
    EXPECT_NE(error.find("0x10"), std::string::npos) << error;
    EXPECT_FALSE(target);
    EXPECT_TRUE(target.Read().Empty());
    EXPECT_FALSE(target.Create(10, -1, 4, &error));
    EXPECT_FALSE(target.Create(int(maxSize) + 1, 10, 0, &error));
    EXPECT_NE(error.find(std::to_string(maxSize)), std::string::npos) << error;
    // a refused Create empties a target that held one
    ASSERT_TRUE(target.Create(4, 4, 0, &error)) << error;
    EXPECT_FALSE(target.Create(0, 0, 0, nullptr));
    EXPECT_FALSE(target);
}

TEST_F(RenderTargetTest, ClampsSubPixelsToTheMaximum) {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    std::string error;
    RenderTarget target;
    ASSERT_TRUE(target.Create(8, 8, int(maxSamples) * 4, &error)) << error;
    EXPECT_LE(target.Samples(), int(maxSamples));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "asking for too many sub-pixels raised a GL error";
}

// Pixel buffers the caller left bound (too small for the target) are neither read by Create nor
// written by Read, and are bound again after.
TEST_F(RenderTargetTest, LeavesTheCallersPixelBuffersAlone) {
    CallersPixelBuffer unpack(GL_PIXEL_UNPACK_BUFFER), pack(GL_PIXEL_PACK_BUFFER);
    std::string error;
    RenderTarget target;
    ASSERT_TRUE(target.Create(32, 32, 0, &error)) << error;
    target.Bind();
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    Image image = target.Read();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    ASSERT_EQ(image.width, 32);
    EXPECT_TRUE(Near(Pixel(image, 5, 7), 0, 255, 0, 1));
    EXPECT_TRUE(unpack.StillBound());
    EXPECT_TRUE(pack.StillBound());
}

TEST_F(RenderTargetTest, LeavesTheCallersBindingsAndMoves) {
    std::string error;
    RenderTarget outer;
    ASSERT_TRUE(outer.Create(4, 4, 0, &error)) << error;
    outer.Bind();
    RenderTarget inner;
    ASSERT_TRUE(inner.Create(8, 8, 4, &error)) << error;
    inner.Read();
    GLint draw = 0, read = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    EXPECT_EQ(GLuint(draw), outer.DrawFramebuffer());
    EXPECT_EQ(GLuint(read), outer.DrawFramebuffer());
    // moved, the target goes with its objects; the old one is empty
    GLuint fbo = inner.DrawFramebuffer();
    RenderTarget moved = std::move(inner);
    EXPECT_EQ(moved.DrawFramebuffer(), fbo);
    EXPECT_FALSE(inner);
    EXPECT_EQ(moved.Read().width, 8);
}

}  // namespace
}  // namespace abinitio::test

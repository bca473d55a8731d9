#include "abinitio/Magnifier.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "abinitio/ContextResources.h"

namespace abinitio {

namespace {

// A rectangle in pixels from gl_VertexID (a 4-vertex strip), no vertex buffer needed.
const char *vertexShader = R"(
    #version 410 core
    uniform vec4 rect;  // x0, y0, x1, y1 in pixels
    uniform vec2 viewport;
    out vec2 uv;
    void main() {
        uv = vec2(gl_VertexID % 2, gl_VertexID / 2);
        gl_Position = vec4(2 * mix(rect.xy, rect.zw, uv) / viewport - 1, 0, 1);
    }
)";

// GL_NEAREST sampling makes each source pixel a solid block.
const char *pixelShader = R"(
    #version 410 core
    in vec2 uv;
    uniform sampler2D image;
    out vec4 pColor;
    void main() { pColor = vec4(texture(image, uv).rgb, 1); }
)";

}  // namespace

// Only stores the sizes: GL objects are made at the first Display.
Magnifier::Magnifier(int2 srcLoc, int2 displaySize, int blockSize)
    : srcLoc(srcLoc), displaySize(displaySize), blockSize(blockSize) {}

Magnifier::Magnifier(int xSource, int ySource, int xDispSize, int yDispSize, int blockSize)
    : Magnifier(int2(xSource, ySource), int2(xDispSize, yDispSize), blockSize) {}

// Whole source pixels that fit the display at blockSize each (at least one).
int2 Magnifier::SourceSize() const {
    int b = std::max(blockSize, 1);
    return int2(std::max(displaySize.i1 / b, 1), std::max(displaySize.i2 / b, 1));
}

// srcLoc is the window's centre pixel.
int2 Magnifier::SourceCorner() const {
    int2 n = SourceSize();
    return int2(srcLoc.i1 - n.i1 / 2, srcLoc.i2 - n.i2 / 2);
}

// Inside the window's pixels.
bool Magnifier::Hit(float x, float y) const {
    int2 c = SourceCorner(), n = SourceSize();
    return x >= c.i1 && x < c.i1 + n.i1 && y >= c.i2 && y < c.i2 + n.i2;
}

// Remembers where in the window the mouse grabbed it.
void Magnifier::Down(float x, float y) { grab = vec2(float(srcLoc.i1) - x, float(srcLoc.i2) - y); }

// Keeps the grab offset while following the mouse.
void Magnifier::Drag(float x, float y) {
    srcLoc = int2(int(std::lround(x + grab.x)), int(std::lround(y + grab.y)));
}

// The program once; the copy of the source window again whenever the window's size changes.
bool Magnifier::Ready(int2 size) {
    if (!program) {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return false;
        GLint oldVao = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &oldVao);
        vao.Create();  // core profile draws need a bound vertex array, even with no attributes
        glBindVertexArray(GLuint(oldVao));
    }
    if (window && int2(window.Width(), window.Height()) == size) return true;
    return window.Create(size.i1, size.i2, 0, nullptr, false);  // colour only, single-sampled
}

// The framebuffer resolved for the magnifiers of an OpenGL ES context (one per context).
struct ResolvedForES {
    RenderTarget target;
};

// A blit rather than glReadPixels: it resolves multisampled framebuffers (which glReadPixels
// refuses) and keeps the pixels on the GPU.
void Magnifier::Display(int2 displayLoc, int width, int height, bool showSrcWindow) {
    if (width <= 0 || height <= 0) return;
    GLint readFbo = 0, drawFbo = 0, oldProgram = 0, oldVao = 0, oldUnit = 0, oldTexture = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo);
    glGetIntegerv(GL_CURRENT_PROGRAM, &oldProgram);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &oldVao);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &oldUnit);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &oldTexture);
    GLboolean depth = glIsEnabled(GL_DEPTH_TEST), scissor = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    int2 n = SourceSize(), c = SourceCorner();
    // OpenGL ES blits from a multisampled framebuffer only to the same rectangle: there the whole
    // framebuffer is resolved first, and the window's part is copied from that. GL_SAMPLES is the draw
    // framebuffer's, so the read one is bound as the draw one to ask (ES 3.0 has no
    // glGetFramebufferParameteriv).
    bool ready = Ready(n);
    GLint samples = 0;
    if (ready && ContextIsES()) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(readFbo));
        glGetIntegerv(GL_SAMPLES, &samples);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFbo));
    }
    if (samples > 0) {
        RenderTarget &resolved = CurrentResources().Get<ResolvedForES>().target;
        std::string error;
        if ((resolved.Width() != width || resolved.Height() != height) &&
            !resolved.Create(width, height, 0, &error, false)) {
            std::fprintf(stderr, "Magnifier: cannot resolve the multisampled framebuffer: %s\n",
                         error.c_str());
            ready = false;  // a blit from it to another rectangle would fail: no magnifier this frame
        } else {
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.DrawFramebuffer());
            glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved.DrawFramebuffer());
        }
    }
    if (ready) {
        // Grey first, then the part of the window that lies inside the framebuffer.
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, window.DrawFramebuffer());
        const GLfloat grey[4] = {.15f, .15f, .15f, 1};
        glClearBufferfv(GL_COLOR, 0, grey);
        int x0 = std::max(c.i1, 0), y0 = std::max(c.i2, 0);
        int x1 = std::min(c.i1 + n.i1, width), y1 = std::min(c.i2 + n.i2, height);
        if (x1 > x0 && y1 > y0)
            glBlitFramebuffer(x0, y0, x1, y1, x0 - c.i1, y0 - c.i2, x1 - c.i1, y1 - c.i2, GL_COLOR_BUFFER_BIT,
                              GL_NEAREST);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFbo));
        // The enlargement: exactly blockSize pixels per source pixel.
        vec2 lo(float(displayLoc.i1), float(displayLoc.i2));
        vec2 hi = lo + vec2(float(n.i1 * blockSize), float(n.i2 * blockSize));
        glUseProgram(program);
        SetUniform(program, "rect", vec4(lo.x, lo.y, hi.x, hi.y));
        SetUniform(program, "viewport", vec2(float(width), float(height)));
        SetUniform(program, "image", 0);
        glBindTexture(GL_TEXTURE_2D, window.ColorTexture());
        vao.Bind();
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        // Outlines just outside the display and the source window, so no magnified pixel is covered.
        draw.SetViewport(width, height);
        draw.SetView(ScreenMode(width, height));
        vec3 frame[4] = {vec3(lo.x - 1, lo.y - 1, 0), vec3(hi.x + 1, lo.y - 1, 0),
                         vec3(hi.x + 1, hi.y + 1, 0), vec3(lo.x - 1, hi.y + 1, 0)};
        draw.LineStrip(frame, 4, frameColor, 1, 2, true);
        if (showSrcWindow) {
            float sx0 = float(c.i1) - .5f, sy0 = float(c.i2) - .5f;
            float sx1 = float(c.i1 + n.i1) + .5f, sy1 = float(c.i2 + n.i2) + .5f;
            vec3 source[4] = {vec3(sx0, sy0, 0), vec3(sx1, sy0, 0), vec3(sx1, sy1, 0), vec3(sx0, sy1, 0)};
            draw.LineStrip(source, 4, srcColor, 1, 1, true);
        }
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFbo));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFbo));
    glBindTexture(GL_TEXTURE_2D, GLuint(oldTexture));
    glActiveTexture(GLenum(oldUnit));
    glBindVertexArray(GLuint(oldVao));
    glUseProgram(oldProgram && glIsProgram(GLuint(oldProgram)) ? GLuint(oldProgram) : 0);  // may be deleted
    if (depth) glEnable(GL_DEPTH_TEST);
    if (scissor) glEnable(GL_SCISSOR_TEST);
}

// The width x height form draws in a viewport at the origin; a viewport elsewhere is widened to the
// framebuffer's corner for the call and restored after, so displayLoc stays in framebuffer pixels.
void Magnifier::Display(int2 displayLoc, bool showSrcWindow) {
    GLint vp[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, vp);
    int width = vp[0] + vp[2], height = vp[1] + vp[3];
    glViewport(0, 0, width, height);
    Display(displayLoc, width, height, showSrcWindow);
    glViewport(vp[0], vp[1], vp[2], vp[3]);
}

// Deletes the GL objects; the next Display makes them again.
void Magnifier::Release() {
    program.Reset();
    vao.Reset();
    window = RenderTarget();
    draw.Release();
}

}  // namespace abinitio

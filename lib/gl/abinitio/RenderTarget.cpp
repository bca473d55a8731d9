#include "abinitio/RenderTarget.h"

#include <algorithm>
#include <cstdio>

#include "abinitio/FileCheck.h"
#include "abinitio/Texture.h"

namespace abinitio {

namespace {

// Saves the framebuffer, renderbuffer and 2-D texture bindings and puts them back when it goes, so
// making or reading a target mid-frame leaves the caller's state as it was.
class SavedBindings {
public:
    SavedBindings() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
        glGetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    }
    ~SavedBindings() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
        glBindRenderbuffer(GL_RENDERBUFFER, GLuint(renderbuffer));
        glBindTexture(GL_TEXTURE_2D, GLuint(texture));
    }
    SavedBindings(const SavedBindings &) = delete;
    SavedBindings &operator=(const SavedBindings &) = delete;

private:
    GLint draw = 0, read = 0, renderbuffer = 0, texture = 0;
};

// Turns the GL's debug output off while it lives (back on when it goes, if it was on), so that a
// storage request the GL cannot meet is reported once, by Create, in words: not also by the debug
// callback for the failed call and for the incomplete framebuffer that follows.
class QuietDebugOutput {
public:
    QuietDebugOutput() {
        if (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))
            was = glIsEnabled(GL_DEBUG_OUTPUT);
        if (was) glDisable(GL_DEBUG_OUTPUT);
    }
    ~QuietDebugOutput() {
        if (was) glEnable(GL_DEBUG_OUTPUT);
    }
    QuietDebugOutput(const QuietDebugOutput &) = delete;
    QuietDebugOutput &operator=(const QuietDebugOutput &) = delete;

private:
    GLboolean was = GL_FALSE;
};

// True when the GL reports GL_OUT_OF_MEMORY, as a storage request it cannot meet leaves (Create
// drains the errors before, so these are its own); any other error is dropped with it.
bool OutOfMemory() {
    bool outOfMemory = false;
    for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) outOfMemory |= e == GL_OUT_OF_MEMORY;
    return outOfMemory;
}

// What storage of w x h pixels of `bytes` bytes and `samples` sub-pixels could not be had, in words.
std::string NoStorage(const char *what, int w, int h, int samples, int bytes) {
    uintmax_t total = uintmax_t(w) * uintmax_t(h) * uintmax_t(std::max(samples, 1)) * uintmax_t(bytes);
    std::string sub = samples > 1 ? ", " + std::to_string(samples) + " samples" : "";
    return "render target: out of memory for the " + std::to_string(w) + "x" + std::to_string(h) + " " +
           what + " (" + SizeInWords(total) + sub + ")";
}

// Makes a renderbuffer of the format (`bytes` a pixel) and sample count (0: single-sampled) and
// attaches it to the bound framebuffer; returns the sub-pixels GL gave, or -1 with *error when the GL
// could not allocate it.
int AttachRenderbuffer(Renderbuffer &rb, GLenum format, GLenum attachment, int w, int h, int samples,
                       const char *what, int bytes, std::string *error) {
    rb.Create();
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
    GLint width = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &width);
    if (OutOfMemory() || width != w) {
        if (error) *error = NoStorage(what, w, h, samples, bytes);
        return -1;
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
    GLint given = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &given);
    return given;
}

// True when the bound framebuffer is complete, else false with *error.
bool Complete(std::string *error) {
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return true;
    char hex[16];
    std::snprintf(hex, sizeof(hex), "0x%04x", status);
    if (error) *error = std::string("render target: framebuffer incomplete (status ") + hex + ")";
    return false;
}

}  // namespace

bool RenderTarget::Create(int w, int h, int requestedSamples, std::string *error, bool withDepth) {
    *this = RenderTarget();
    GLint maxSize = 0, maxSamples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (w <= 0 || h <= 0 || w > maxSize || h > maxSize) {
        if (error)
            *error = "render target: size " + std::to_string(w) + "x" + std::to_string(h) +
                     " is outside 1.." + std::to_string(maxSize);
        return false;
    }
    SavedBindings saved;
    PrintGLErrors("GL error before RenderTarget::Create");  // the caller's, so that those after are ours
    QuietDebugOutput quiet;
    auto fail = [&] {
        *this = RenderTarget();
        return false;
    };
    // The picture itself: a texture, so demos can sample it and Read can read it.
    color.Create();
    glBindTexture(GL_TEXTURE_2D, color);
    UploadTexels(GL_RGBA8, w, h, GL_RGBA, nullptr);  // storage only: not from a caller's unpack buffer
    GLint given = w;  // WebGL2 cannot say: its GL_OUT_OF_MEMORY alone tells there
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &given);
    if (OutOfMemory() || given != w) {
        if (error) *error = NoStorage("colour texture", w, h, 0, 4);
        return fail();
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    fbo.Create();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    int sub = std::min(requestedSamples, int(maxSamples));  // llvmpipe allows 4, not 8
    if (sub <= 1 && withDepth &&
        AttachRenderbuffer(depth, GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT, w, h, 0, "depth buffer",
                           4, error) < 0)
        return fail();
    if (!Complete(error)) return fail();
    if (sub > 1) {
        msaaFbo.Create();
        glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo);
        samples = AttachRenderbuffer(msaaColor, GL_RGBA8, GL_COLOR_ATTACHMENT0, w, h, sub,
                                     "multisampled colour buffer", 4, error);
        if (samples < 0) return fail();
        if (withDepth && AttachRenderbuffer(msaaDepth, GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT, w, h,
                                            sub, "multisampled depth buffer", 4, error) < 0)
            return fail();
        if (!Complete(error)) return fail();
    }
    width = w, height = h;
    Clear();
    return true;
}

// New storage holds undefined values: start from a cleared picture, as a window does. glClearBuffer
// leaves the caller's clear colour and depth alone.
void RenderTarget::Clear() {
    const GLfloat black[4] = {0, 0, 0, 1};
    for (GLuint f : {fbo.Id(), msaaFbo.Id()}) {
        if (!f) continue;
        glBindFramebuffer(GL_FRAMEBUFFER, f);
        glClearBufferfv(GL_COLOR, 0, black);
        if (depth || msaaDepth) glClearBufferfi(GL_DEPTH_STENCIL, 0, 1, 0);
    }
}

void RenderTarget::Bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, DrawFramebuffer());
    glViewport(0, 0, width, height);
}

void RenderTarget::Resolve() const {
    if (!msaaFbo) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

Image RenderTarget::Read() const {
    if (!fbo) return Image();
    SavedBindings saved;
    Resolve();
    Image image(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    // the Image's rows are packed, and a pixel pack buffer the caller left bound would take the
    // pixels instead of the Image: alignment 1 and none bound while reading, both put back after
    GLint alignment = 4, packBuffer = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &packBuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (packBuffer) glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    if (packBuffer) glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(packBuffer));
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    return image;
}

}  // namespace abinitio

// RenderTarget.h: an offscreen picture to draw into — a colour texture and, unless asked not to, a
// depth+stencil buffer — multisampled when more than one sub-pixel is asked for (clamped to
// GL_MAX_SAMPLES), resolved into the texture and read back into an Image. Move-only: its GL objects
// go with it.
//
//   RenderTarget target;
//   if (!target.Create(512, 512, 4, &error)) ...;   // 4 sub-pixels (or as many as GL allows)
//   target.Bind();  ... draw ...;  Image picture = target.Read();
#pragma once
#include <string>

#include "abinitio/GLObjects.h"
#include "abinitio/Image.h"

namespace abinitio {

class RenderTarget {
public:
    // (Re)creates a width x height target, cleared to opaque black (depth 1); samples <= 1 makes it
    // single-sampled. False with *error, the target left empty, when the size is outside
    // 1..GL_MAX_RENDERBUFFER_SIZE or the framebuffer is incomplete. The caller's bindings stay.
    bool Create(int width, int height, int samples = 0, std::string *error = nullptr, bool depth = true);
    // The framebuffer to draw into: the multisampled one, if there is one.
    GLuint DrawFramebuffer() const { return msaaFbo ? msaaFbo.Id() : fbo.Id(); }
    // Binds the framebuffer to draw into, with a viewport covering the target.
    void Bind() const;
    // Averages the sub-pixels into the colour texture (nothing to do when single-sampled); leaves
    // the multisampled framebuffer bound for reading and the resolved one for drawing.
    void Resolve() const;
    // The colour texture (GL_NEAREST, clamped to the edge), up to date after Resolve.
    GLuint ColorTexture() const { return color; }
    // Resolves and reads the picture back; the caller's framebuffer bindings stay.
    Image Read() const;
    int Width() const { return width; }
    int Height() const { return height; }
    // The sub-pixels GL allocated (it may give more than asked, never fewer); 0 when single-sampled.
    int Samples() const { return samples; }
    explicit operator bool() const { return bool(fbo); }

private:
    void Clear();
    int width = 0, height = 0, samples = 0;
    Framebuffer fbo, msaaFbo;  // fbo holds the texture (and depth when single-sampled)
    Texture color;
    Renderbuffer depth, msaaColor, msaaDepth;
};

}  // namespace abinitio

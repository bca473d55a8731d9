// BookGL.h: what the book tests share: a headless context (skipping, with the reason, where there
// is none) and a small framebuffer to run the book's fragments in and read their pixels back.
// Namespaced abinitio:: names only here; the tests themselves use the book's headers without any.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "GLXtras.h"
#include "abinitio/Demo.h"
#include "abinitio/Headless.h"

namespace booktest {

using Profile = abinitio::Profile;

// An RGBA8 colour and 24-bit depth framebuffer, bound for drawing and reading, viewport set to it.
class Target {
public:
    Target(int width, int height) : width(width), height(height) {
        glGenFramebuffers(1, &fbo);
        glGenRenderbuffers(1, &color);
        glGenRenderbuffers(1, &depth);
        glBindRenderbuffer(GL_RENDERBUFFER, color);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        glViewport(0, 0, width, height);
    }
    Target(const Target &) = delete;
    Target &operator=(const Target &) = delete;
    ~Target() {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &color);
        glDeleteRenderbuffers(1, &depth);
    }
    // True when the framebuffer can be drawn into.
    bool Complete() const { return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE; }
    int width, height;

private:
    GLuint fbo = 0, color = 0, depth = 0;
};

// A pixel (x, y from the lower left) as 0..255 channels.
struct Rgba {
    int r, g, b, a;
};
inline Rgba Pixel(int x, int y) {
    unsigned char p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return {p[0], p[1], p[2], p[3]};
}
// True when every colour channel is within tolerance of (r, g, b).
inline bool Near(Rgba p, int r, int g, int b, int tolerance = 8) {
    return std::abs(p.r - r) <= tolerance && std::abs(p.g - g) <= tolerance && std::abs(p.b - b) <= tolerance;
}
inline std::ostream &operator<<(std::ostream &o, Rgba p) {
    return o << "(" << p.r << ", " << p.g << ", " << p.b << ", " << p.a << ")";
}

}  // namespace booktest

// Makes the headless context of the profile current, or skips the test with the reason.
#define BOOK_GL_OR_SKIP(profile)                                                               \
    do {                                                                                       \
        std::string why_;                                                                      \
        if (!::abinitio::MakeHeadlessContextCurrent(profile, &why_))                           \
            GTEST_SKIP() << "no OpenGL context here (" << why_ << "); the fragment needs one"; \
    } while (0)

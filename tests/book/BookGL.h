// BookGL.h: what the book tests share: a headless context (skipping, with the reason, where there
// is none) and a small framebuffer to run the book's fragments in and read their pixels back.
// Namespaced abinitio:: names only here; the tests themselves use the book's headers without any.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "GLXtras.h"
#include "abinitio/Demo.h"
#include "abinitio/Headless.h"
#include "abinitio/RenderTarget.h"

namespace booktest {

using Profile = abinitio::Profile;

// An RGBA8 colour and depth framebuffer, bound for drawing and reading, viewport set to it.
class Target {
public:
    Target(int width, int height) : width(width), height(height) {
        target.Create(width, height);
        target.Bind();
    }
    Target(const Target &) = delete;
    Target &operator=(const Target &) = delete;
    ~Target() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }
    // True when the framebuffer can be drawn into.
    bool Complete() const { return bool(target); }
    int width, height;

private:
    abinitio::RenderTarget target;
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

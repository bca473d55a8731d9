// BookCanvas.h: what the book tests of chapters 12-22 share: the headless core-profile context with an
// offscreen picture to draw into (the book's window), pixel reads, and a temporary image file.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "abinitio/Draw.h"
#include "abinitio/Headless.h"
#include "abinitio/Image.h"
#include "abinitio/RenderTarget.h"

namespace bookcanvas {

// An offscreen width x height picture made the draw framebuffer, with the viewport on it.
class Canvas {
public:
    // False with *why if there is no GL context or framebuffer here.
    bool Begin(int w, int h, std::string *why) {
        width = w;
        height = h;
        if (!abinitio::MakeHeadlessContextCurrent(abinitio::Profile::Core, why)) return false;
        if (!target.Create(w, h, 0, why)) return false;
        target.Bind();
        abinitio::SetDrawViewport(w, h);  // as a window's resize callback would, for Draw's pixel sizes
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        return true;
    }
    abinitio::Image Read() const { return target.Read(); }
    int width = 0, height = 0;

private:
    abinitio::RenderTarget target;
};

// Channels 0..255 of pixel (x, y), y from the bottom.
struct Rgb {
    int r = 0, g = 0, b = 0;
};
inline Rgb Pixel(const abinitio::Image &image, int x, int y) {
    const uint8_t *p = image.At(x, y);
    return {p[0], p[1], p[2]};
}

// The number of pixels within radius of (cx, cy) for which pred holds.
template <class Pred>
int CountNear(const abinitio::Image &image, float cx, float cy, int radius, Pred pred) {
    int n = 0;
    for (int y = int(cy) - radius; y <= int(cy) + radius; y++)
        for (int x = int(cx) - radius; x <= int(cx) + radius; x++)
            if (x >= 0 && y >= 0 && x < image.width && y < image.height && pred(Pixel(image, x, y))) n++;
    return n;
}

// A path for a temporary file of this test program.
inline std::string TempPath(const std::string &name) {
    const char *dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/abinitio_book_" + name;
}

}  // namespace bookcanvas

// Skips the test (with the reason) where there is no OpenGL context.
#define BOOK_CANVAS(canvas, w, h)                                                      \
    bookcanvas::Canvas canvas;                                                         \
    {                                                                                  \
        std::string why_;                                                              \
        if (!canvas.Begin(w, h, &why_)) GTEST_SKIP() << "no OpenGL context: " << why_; \
    }

// Cube.h: what the probes of the cube demos (ch07 cube-persp and extruded-letter, ch08 cube-camera,
// ch09 faceted-cube) measure in a picture — the extent of whatever is not background inside one
// viewport, runs of line pixels along a row — and the key and drag scripts they send.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "Harness.h"

namespace abinitio::test::probes {

// The pixels of a rectangle that differ from the background: how many, and their bounding box.
struct Extent {
    int count = 0, x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    int Width() const { return count ? x1 - x0 + 1 : 0; }
    int Height() const { return count ? y1 - y0 + 1 : 0; }
    float CentreX() const { return (x0 + x1) / 2.f; }
    float CentreY() const { return (y0 + y1) / 2.f; }
    // Fraction of the bounding box that is covered.
    float Fill() const { return count ? float(count) / (Width() * Height()) : 0; }
};

// The cleared colour: the lower-left pixel, which no cube reaches.
inline Rgb Background(const Image &image) { return Pixel(image, 0, 0); }

// True when p is not the background (a clear is exact, so a small tolerance suffices).
inline bool IsShape(Rgb p, Rgb background) { return Distance(p, background) > 6; }

// Extent of the non-background pixels with xBegin <= x < xEnd (the whole height).
inline Extent Measure(const Image &image, int xBegin, int xEnd) {
    Extent e;
    Rgb bg = Background(image);
    for (int y = 0; y < image.height; y++)
        for (int x = xBegin; x < xEnd; x++)
            if (IsShape(Pixel(image, x, y), bg)) {
                e.count++;
                e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x);
                e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
            }
    return e;
}
// The left and right halves of the window, the two viewports.
inline Extent Left(const Image &image) { return Measure(image, 0, image.width / 2); }
inline Extent Right(const Image &image) { return Measure(image, image.width / 2, image.width); }

// Centres of the runs of non-background pixels along row y, for xBegin <= x < xEnd.
inline std::vector<float> Crossings(const Image &image, int y, int xBegin, int xEnd) {
    std::vector<float> centres;
    Rgb bg = Background(image);
    int start = -1;
    for (int x = xBegin; x <= xEnd; x++) {
        bool in = x < xEnd && IsShape(Pixel(image, x, y), bg);
        if (in && start < 0) start = x;
        if (!in && start >= 0) {
            centres.push_back((start + x - 1) / 2.f);
            start = -1;
        }
    }
    return centres;
}

// An events script of n presses of key (with "shift" or ""), 10 ms apart from t = 0.01 s.
inline std::string Presses(const std::string &key, int n, const std::string &mods = "") {
    std::string script;
    for (int i = 1; i <= n; i++)
        script += std::to_string(i * .01) + " key " + key + (mods.empty() ? "" : " " + mods) + "; ";
    return script;
}

// An events script of one left-button drag from (x, y) by (dx, dy) pixels, starting at time t: two
// moves 0.05 s apart (halfway, then there), up 0.05 s later.
inline std::string Drag(float x, float y, float dx, float dy, double t = .1, const std::string &mods = "") {
    return DragScript(vec2(x, y), vec2(x + dx, y + dy), mods, true, {t, .05, 2});
}

}  // namespace abinitio::test::probes

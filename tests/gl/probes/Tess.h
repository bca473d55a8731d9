// Tess.h: what the probes of the tessellation demos (ch19 tess-terrain, tess-sphere, tess-shapes,
// tess-curve) share: the picture and status after level keys, the status a quad level gives, and
// masks of the pixels a picture covers.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "Harness.h"

namespace abinitio::test::probes {

// The level keys as the events script names them: - and = step the level, shift halves or doubles it.
inline const std::string kMinus = "-", kPlus = "=", kHalve = "- shift", kDouble = "= shift";

// A demo's picture and status (at size x size) after the keys, pressed 10 ms apart, each followed
// by a frame.
inline Shown RunWithKeys(const std::string &id, const std::string &variant, int size,
                         const std::vector<std::string> &keys = {}) {
    std::string script;
    for (size_t i = 0; i < keys.size(); i++)
        script += std::to_string(.01 * (i + 1)) + " key " + keys[i] + "; ";
    return RenderWithStatus(id, variant, size, size, .01 * (keys.size() + 1), script);
}

// "level L: 2L^2 triangles", as the quad demos' status reads.
inline std::string QuadStatus(int level) {
    return "level " + std::to_string(level) + ": " + std::to_string(2 * level * level) + " triangles";
}

// Covered pixels: those not the background colour (read from the lower-left corner).
inline std::vector<bool> Coverage(const Image &image, int tolerance = 12) {
    std::vector<bool> covered(size_t(image.width) * image.height);
    Rgb background = Pixel(image, 0, 0);
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            covered[size_t(y) * image.width + x] = Distance(Pixel(image, x, y), background) > tolerance;
    return covered;
}

// Pixels set in a but with no pixel of b within r (a square neighbourhood), masks of size x size.
inline int Outside(const std::vector<bool> &a, const std::vector<bool> &b, int size, int r) {
    int n = 0;
    for (int y = 0; y < size; y++)
        for (int x = 0; x < size; x++) {
            if (!a[size_t(y) * size + x]) continue;
            bool near = false;
            for (int dy = -r; dy <= r && !near; dy++)
                for (int dx = -r; dx <= r && !near; dx++) {
                    int u = x + dx, v = y + dy;
                    near = u >= 0 && v >= 0 && u < size && v < size && b[size_t(v) * size + u];
                }
            n += !near;
        }
    return n;
}

// How many pixels the mask covers.
inline int Count(const std::vector<bool> &mask) { return int(std::count(mask.begin(), mask.end(), true)); }

}  // namespace abinitio::test::probes

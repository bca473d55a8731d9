// Texels.h: what the probes of the textured demos (ch12 textured-triangle, textured-face,
// textured-cube) share: image assets read as the demos read them, the texel at a uv, and how busy
// (textured) a surface looks.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "Harness.h"
#include "abinitio/Texture.h"

namespace abinitio::test::probes {

inline bool Inside(const Image &image, vec2 s, int margin = 0) {
    return s.x >= margin && s.y >= margin && s.x < image.width - margin && s.y < image.height - margin;
}

// An image asset read as the demos' LoadTexture reads it (bottom row first, so row 0 is v = 0).
inline const Image &Asset(const std::string &name) {
    static std::vector<std::pair<std::string, Image>> cache;
    for (auto &c : cache)
        if (c.first == name) return c.second;
    Image image;
    std::string error;
    EXPECT_TRUE(ReadImage(FindAsset("textures/" + name), image, &error)) << error;
    cache.push_back({name, image});
    return cache.back().second;
}

inline Rgb Texel(const Image &t, int x, int y) {
    x = std::clamp(x, 0, t.width - 1), y = std::clamp(y, 0, t.height - 1);
    const uint8_t *p = t.At(x, y);
    return {p[0], p[1], p[2]};
}

// The texel at uv (repeating, as GL_REPEAT does), and whether the texture is the same all around it
// within radius texels, so that filtering and a fraction of a pixel's error cannot change the colour.
inline bool UniformTexel(const Image &t, vec2 uv, int radius, Rgb &texel) {
    float u = uv.x - std::floor(uv.x), v = uv.y - std::floor(uv.y);
    int x = int(u * t.width), y = int(v * t.height);
    if (x < radius || y < radius || x >= t.width - radius || y >= t.height - radius) return false;
    texel = Texel(t, x, y);
    for (int dy = -radius; dy <= radius; dy += 2)
        for (int dx = -radius; dx <= radius; dx += 2)
            if (Distance(Texel(t, x + dx, y + dy), texel) > 12) return false;
    return true;
}

// Of the probe points whose texel is uniform, how many pixels show that texel.
struct Matches {
    int checked = 0, matched = 0;
    double Fraction() const { return checked ? double(matched) / checked : 0; }
};

// Texture detail: the mean colour step between horizontally adjacent pixels on the face (a plain,
// smoothly shaded surface steps little; a photo a lot), and how many pixels it was measured on.
inline double Busyness(const Image &image, int *count = nullptr) {
    Rgb background = Pixel(image, 2, 2);
    double sum = 0;
    int n = 0;
    for (int y = 0; y < image.height; y++)
        for (int x = 1; x + 2 < image.width; x++) {
            Rgb a = Pixel(image, x - 1, y), b = Pixel(image, x, y), c = Pixel(image, x + 1, y);
            if (Distance(a, background) < 20 || Distance(b, background) < 20 || Distance(c, background) < 20)
                continue;
            sum += Distance(a, b);
            n++;
        }
    if (count) *count = n;
    return n ? sum / n : 0;
}

}  // namespace abinitio::test::probes

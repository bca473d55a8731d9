#include "abinitio/ImageOps.h"

#include <algorithm>
#include <cmath>

namespace abinitio {

namespace {

// A colour channel 0..1 as a byte, rounded and clamped.
uint8_t Byte(float v) { return uint8_t(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); }

// Sets pixel (x, y) to colour c, opaque.
void Put(Image &image, int x, int y, vec3 c) {
    uint8_t *p = image.At(x, y);
    p[0] = Byte(c.x), p[1] = Byte(c.y), p[2] = Byte(c.z), p[3] = 255;
}

// A well-mixed 32-bit hash (the "lowbias32" finaliser), so lattice values look random yet repeat per seed.
uint32_t Hash(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

// Pseudo-random value 0..1 at lattice point (i, j) of one octave.
float Lattice(int i, int j, int octave, uint32_t seed) {
    uint32_t h = Hash(seed ^ Hash(uint32_t(i) ^ Hash(uint32_t(j) ^ Hash(uint32_t(octave) + 0x9e3779b9U))));
    return float(h >> 8) / float(1 << 24);
}

// Smooth step 3t^2 - 2t^3, so the noise has no creases along lattice lines.
float Fade(float t) { return t * t * (3 - 2 * t); }

// Value noise 0..1 at (u, v) in lattice units, with the lattice wrapped every `period` cells so it tiles.
float ValueNoise(float u, float v, int period, int octave, uint32_t seed) {
    int i = int(std::floor(u)), j = int(std::floor(v));
    float fu = Fade(u - i), fv = Fade(v - j);
    auto at = [&](int a, int b) {
        return Lattice(((a % period) + period) % period, ((b % period) + period) % period, octave, seed);
    };
    float bottom = at(i, j) + (at(i + 1, j) - at(i, j)) * fu;
    float top = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * fu;
    return bottom + (top - bottom) * fv;
}

}  // namespace

Image Checkerboard(int size, int squares, vec3 color1, vec3 color2) {
    size = std::max(size, 1);
    squares = std::clamp(squares, 1, size);
    Image image(size, size);
    for (int y = 0; y < size; y++)
        for (int x = 0; x < size; x++) {
            // Square index by integer arithmetic, so 1-pixel squares alternate exactly.
            int sx = x * squares / size, sy = y * squares / size;
            Put(image, x, y, (sx + sy) % 2 == 0 ? color1 : color2);
        }
    return image;
}

Image NoiseHeightField(int size, int cells, int octaves, uint32_t seed) {
    size = std::max(size, 1);
    cells = std::max(cells, 1);
    octaves = std::max(octaves, 1);
    Image image(size, size);
    for (int y = 0; y < size; y++)
        for (int x = 0; x < size; x++) {
            float sum = 0, amplitude = 1, total = 0;
            int period = cells;
            for (int o = 0; o < octaves; o++, period *= 2, amplitude /= 2) {
                // Pixel centres in lattice units of this octave.
                float u = (x + .5f) * period / size, v = (y + .5f) * period / size;
                sum += amplitude * ValueNoise(u, v, period, o, seed);
                total += amplitude;
            }
            float h = sum / total;
            Put(image, x, y, vec3(h, h, h));
        }
    return image;
}

float Height(const Image &heightMap, int x, int y) {
    const uint8_t *p = heightMap.At(x, y);
    return (float(p[0]) + p[1] + p[2]) / (3 * 255.f);
}

Image GetNormals(const Image &heightMap, float depthIncline) {
    int w = heightMap.width, h = heightMap.height;
    Image normals(w, h);
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            // Central differences inside the image, one-sided at the edges (as the book's Normal(i, j)).
            int i1 = std::max(i - 1, 0), i2 = std::min(i + 1, w - 1);
            int j1 = std::max(j - 1, 0), j2 = std::min(j + 1, h - 1);
            // Pixel steps in the canonical (-1,-1)..(1,1) square: 2/w per pixel (float, unlike the book's
            // 2/imgWidth).
            vec3 vx(float(i2 - i1) * 2.f / w, 0,
                    depthIncline * (Height(heightMap, i2, j) - Height(heightMap, i1, j)));
            vec3 vy(0, float(j2 - j1) * 2.f / h,
                    depthIncline * (Height(heightMap, i, j2) - Height(heightMap, i, j1)));
            vec3 n = cross(vx, vy);
            // A 1-pixel-wide or -high map has a zero step: its normal is straight up.
            n = length(n) > 0 ? normalize(n) : vec3(0, 0, 1);
            Put(normals, i, j, .5f * (n + vec3(1, 1, 1)));
        }
    return normals;
}

bool GetNormals(const std::string &heightFile, Image &normals, float depthIncline, std::string *error) {
    Image heights;
    if (!ReadImage(heightFile, heights, error)) return false;
    normals = GetNormals(heights, depthIncline);
    return true;
}

vec3 DecodeNormal(const uint8_t *rgb) {
    vec3 n(rgb[0] / 127.5f - 1, rgb[1] / 127.5f - 1, rgb[2] / 127.5f - 1);
    return length(n) > 0 ? normalize(n) : vec3(0, 0, 1);
}

}  // namespace abinitio

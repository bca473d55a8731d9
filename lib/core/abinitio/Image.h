// Image.h: an RGBA8 picture in memory, PNG read/write, and the comparison used by golden tests.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace abinitio {

// RGBA, 8 bits a channel, rows stored bottom-up as OpenGL reads them (row 0 is the bottom row).
struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;  // width*height*4
    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(size_t(w) * h * 4, 0) {}
    bool Empty() const { return width == 0 || height == 0; }
    // Pointer to pixel (x, y), y measured from the bottom.
    uint8_t *At(int x, int y) { return &pixels[(size_t(y) * width + x) * 4]; }
    const uint8_t *At(int x, int y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

// Writes a PNG (top row first, as viewers expect); on failure returns false and sets *error.
bool WritePNG(const std::string &path, const Image &image, std::string *error = nullptr);

// Reads PNG, JPEG, TGA or BMP into RGBA, bottom row first; on failure returns false and sets *error.
bool ReadImage(const std::string &path, Image &image, std::string *error = nullptr);

// The result of comparing two images channel by channel.
struct ImageDiff {
    bool sameSize = false;
    int maxDifference = 0;       // largest channel difference (0..255)
    double failingFraction = 0;  // fraction of pixels with a channel difference above the tolerance
    Image diff;                  // the differing pixels in red over a dimmed copy of the expected image
};

// Compares actual with expected; a pixel fails when any channel differs by more than tolerance.
ImageDiff CompareImages(const Image &actual, const Image &expected, int tolerance);

}  // namespace abinitio

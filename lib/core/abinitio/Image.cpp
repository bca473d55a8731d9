#include "abinitio/Image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace abinitio {

bool WritePNG(const std::string &path, const Image &image, std::string *error) {
    if (image.Empty()) {
        if (error) *error = "cannot write an empty image to " + path;
        return false;
    }
    // Flip to top-down rows here rather than with stbi_flip_vertically_on_write, whose state is global.
    std::vector<uint8_t> flipped(image.pixels.size());
    size_t row = size_t(image.width) * 4;
    for (int y = 0; y < image.height; y++)
        std::memcpy(&flipped[(image.height - 1 - y) * row], &image.pixels[y * row], row);
    if (!stbi_write_png(path.c_str(), image.width, image.height, 4, flipped.data(), int(row))) {
        if (error) *error = "cannot write " + path + " (is the folder there and writable?)";
        return false;
    }
    return true;
}

bool ReadImage(const std::string &path, Image &image, std::string *error) {
    int w = 0, h = 0, n = 0;
    uint8_t *data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data) {
        if (error) *error = "cannot read image " + path + ": " + stbi_failure_reason();
        return false;
    }
    image = Image(w, h);
    size_t row = size_t(w) * 4;
    for (int y = 0; y < h; y++) std::memcpy(&image.pixels[(h - 1 - y) * row], data + y * row, row);
    stbi_image_free(data);
    return true;
}

ImageDiff CompareImages(const Image &actual, const Image &expected, int tolerance) {
    ImageDiff result;
    result.sameSize = actual.width == expected.width && actual.height == expected.height;
    if (!result.sameSize) {
        result.maxDifference = 255;
        result.failingFraction = 1;
        return result;
    }
    result.diff = Image(expected.width, expected.height);
    size_t failing = 0, count = size_t(expected.width) * expected.height;
    for (size_t i = 0; i < count; i++) {
        const uint8_t *a = &actual.pixels[i * 4], *e = &expected.pixels[i * 4];
        int d = 0;
        for (int c = 0; c < 4; c++) d = std::max(d, std::abs(int(a[c]) - int(e[c])));
        result.maxDifference = std::max(result.maxDifference, d);
        uint8_t *out = &result.diff.pixels[i * 4];
        if (d > tolerance) {
            failing++;
            out[0] = 255, out[1] = 0, out[2] = 0;
        } else {
            for (int c = 0; c < 3; c++) out[c] = uint8_t(e[c] / 4);
        }
        out[3] = 255;
    }
    result.failingFraction = count ? double(failing) / count : 0;
    return result;
}

}  // namespace abinitio

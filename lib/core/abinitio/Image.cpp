#include "abinitio/Image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "abinitio/FileCheck.h"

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

namespace {

// stb's terse failure reason (which may be null) in words, with stb's own word kept for searches.
std::string DecodeFailureInWords(const char *reason) {
    std::string stb = reason ? reason : "";
    std::string words;
    if (stb.empty())
        words = "its data is corrupt or of an unsupported kind";
    else if (stb == "outofmem")
        words = "there is not enough memory to decode it";
    else if (stb == "outofdata" || stb.find("truncated") != std::string::npos || stb == "no IDAT" ||
             stb == "bad file")
        words = "the file ends before its image data does (truncated?)";
    else if (stb == "unknown image type")
        words = "it is not an image stb reads (PNG, JPEG, BMP, TGA, GIF, PSD, HDR, PIC or PNM)";
    else if (stb == "too large")
        words = "its header declares an image too large to decode";
    else
        words = "its data is corrupt";
    return stb.empty() ? words : words + " (stb: " + stb + ")";
}

}  // namespace

bool ReadImage(const std::string &path, Image &image, std::string *error) {
    // The file is read first (refusing a folder, FIFO or device without blocking), then decoded from
    // memory, so stb never opens anything itself.
    std::string bytes;
    std::string why;
    if (!ReadTextFile(path, bytes, &why, kMaxImageFileBytes)) {
        if (error) *error = "cannot read image " + why;
        return false;
    }
    auto fail = [&](const std::string &what) {
        if (error) *error = "cannot read image " + path + ": " + what;
        return false;
    };
    if (bytes.empty()) return fail("the file is empty");
    if (bytes.size() > size_t(INT32_MAX)) return fail("the file is too large");
    auto *buffer = reinterpret_cast<const stbi_uc *>(bytes.data());
    int w = 0, h = 0, n = 0;
    if (!stbi_info_from_memory(buffer, int(bytes.size()), &w, &h, &n))
        return fail(DecodeFailureInWords(stbi_failure_reason()));
    if (w <= 0 || h <= 0) return fail("its header declares an empty image");
    if (w > kMaxImageSide || h > kMaxImageSide || (long long)w * h > kMaxImagePixels)
        return fail("its header declares " + std::to_string(w) + " x " + std::to_string(h) +
                    " pixels, more than the limit of " + std::to_string(kMaxImageSide) + " a side and " +
                    std::to_string(kMaxImagePixels >> 20) + " M pixels in all");
    uint8_t *data = stbi_load_from_memory(buffer, int(bytes.size()), &w, &h, &n, 4);
    if (!data) return fail(DecodeFailureInWords(stbi_failure_reason()));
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

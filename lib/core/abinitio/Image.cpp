#include "abinitio/Image.h"

// The web build (web/) has no libjpeg or libpng: stb reads its (trusted, bundled) PNG and JPEG.
#ifndef ABINITIO_STB_IMAGES_ONLY
#include <jpeglib.h>
#include <png.h>
#endif
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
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
    else if (stb == "outofdata" || stb.find("truncated") != std::string::npos || stb == "bad file")
        words = "the file ends before its image data does (truncated?)";
    else if (stb == "unknown image type")
        words = "it is not an image this reader knows (PNG, JPEG, BMP or TGA)";
    else if (stb == "too large")
        words = "its header declares an image too large to decode";
    else
        words = "its data is corrupt";
    return stb.empty() ? words : words + " (stb: " + stb + ")";
}

// Empty when a header's w x h is within the limits, else why not.
std::string SizeProblem(long long w, long long h) {
    if (w <= 0 || h <= 0) return "its header declares an empty image";
    if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels)
        return "its header declares " + std::to_string(w) + " x " + std::to_string(h) +
               " pixels, more than the limit of " + std::to_string(kMaxImageSide) + " a side and " +
               std::to_string(kMaxImagePixels >> 20) + " M pixels in all";
    return "";
}

// Empty when a compressed file of `bytes` bytes can hold w x h pixels, else why not: a header may
// declare up to the pixel limit (256 MB of pixels to allocate) in a few bytes, so it is checked
// against the most pixels a byte of the format can code before anything is allocated.
std::string BytesProblem(long long w, long long h, size_t bytes, long long pixelsPerByte) {
    if (w * h <= pixelsPerByte * (long long)bytes) return "";
    return "its header declares " + std::to_string(w) + " x " + std::to_string(h) +
           " pixels, more than a file of " + std::to_string(bytes) + " bytes can hold";
}

#ifndef ABINITIO_STB_IMAGES_ONLY
// libjpeg's error manager, which jumps back to the decoder (libjpeg's own exits the program) with
// the message in words; warnings (corrupt or missing data that libjpeg would paper over) count as
// errors too, so a damaged file is refused rather than shown half grey.
struct JpegErrors {
    jpeg_error_mgr manager;
    jmp_buf back;
    char message[JMSG_LENGTH_MAX];
};

// libjpeg's error_exit: keep the message and jump back.
[[noreturn]] void JpegFail(j_common_ptr info) {
    auto *errors = reinterpret_cast<JpegErrors *>(info->err);
    errors->manager.format_message(info, errors->message);
    std::longjmp(errors->back, 1);
}

// libjpeg's emit_message: a warning (level -1) fails; trace messages are dropped.
void JpegMessage(j_common_ptr info, int level) {
    if (level < 0) JpegFail(info);
}

// Decodes JPEG bytes with libjpeg-turbo into image (a fresh one: on failure it may be half written);
// false with why on failure. Only plain data lives in this frame, as longjmp skips destructors.
bool DecodeJpeg(const std::string &bytes, Image &image, std::string &why) {
    jpeg_decompress_struct info;
    JpegErrors errors;
    info.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = JpegFail;
    errors.manager.emit_message = JpegMessage;
    errors.message[0] = 0;
    if (setjmp(errors.back)) {
        jpeg_destroy_decompress(&info);
        why = std::string("its JPEG data is corrupt: ") + errors.message;
        return false;
    }
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, reinterpret_cast<const unsigned char *>(bytes.data()), (unsigned long)bytes.size());
    jpeg_read_header(&info, TRUE);
    why = SizeProblem(info.image_width, info.image_height);
    // Huffman coding spends at least one bit on each 8x8 block (its DC code, in a sequential or a
    // progressive file): 512 pixels a byte. Arithmetic coding has no such floor; only the limit applies.
    if (why.empty() && !info.arith_code)
        why = BytesProblem(info.image_width, info.image_height, bytes.size(), 512);
    if (why.empty() && (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK))
        why = "it is a CMYK JPEG (only grey and colour JPEGs are read)";
    if (!why.empty()) {
        jpeg_destroy_decompress(&info);
        return false;
    }
    info.out_color_space = JCS_EXT_RGBA;
    jpeg_start_decompress(&info);
    image = Image(int(info.output_width), int(info.output_height));
    while (info.output_scanline < info.output_height) {
        JSAMPROW row = image.At(0, image.height - 1 - int(info.output_scanline));  // JPEG rows run top down
        jpeg_read_scanlines(&info, &row, 1);
    }
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
    return true;
}

// The bytes libpng reads from, and the message of its error (libpng's own handler exits).
struct PngSource {
    const std::string &bytes;
    size_t at = 0;
    char message[200] = "";
};

// libpng's error handler: keep the message and jump back to DecodePng.
[[noreturn]] void PngFail(png_structp png, png_const_charp message) {
    auto *source = static_cast<PngSource *>(png_get_error_ptr(png));
    std::snprintf(source->message, sizeof source->message, "%s", message);
    png_longjmp(png, 1);
}

// libpng's warnings (an unusual colour profile, a damaged ancillary chunk) do not stop a picture.
void PngWarning(png_structp, png_const_charp) {}

// libpng's read function, from memory.
void PngRead(png_structp png, png_bytep out, size_t n) {
    auto *source = static_cast<PngSource *>(png_get_io_ptr(png));
    if (n > source->bytes.size() - source->at)
        png_error(png, "the file ends before the image does (truncated?)");
    std::memcpy(out, source->bytes.data() + source->at, n);
    source->at += n;
}

// Decodes PNG bytes with libpng into image (a fresh one: on failure it may be half written) as 8-bit
// RGBA, 16-bit channels cut to their high byte and no gamma applied (as stb and the book's stbi_load
// read them); false with why on failure. Only plain data lives in this frame (longjmp).
bool DecodePng(const std::string &bytes, Image &image, std::string &why) {
    PngSource source{bytes};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, PngFail, PngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        return why = "there is not enough memory to decode it", false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return why = std::string("its PNG data is corrupt: ") + source.message, false;
    }
    png_set_read_fn(png, &source, PngRead);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    why = SizeProblem(w, h);
    // deflate codes at most 1032 bytes in one, and a 1-bit grey row holds 8 pixels a byte
    if (why.empty()) why = BytesProblem(w, h, bytes.size(), 8 * 1032);
    if (!why.empty()) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_set_strip_16(png);
    png_set_packing(png);
    png_set_palette_to_rgb(png);
    png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    png_set_gray_to_rgb(png);
    png_set_filler(png, 0xFF, PNG_FILLER_AFTER);  // opaque alpha where the file has none
    int passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != size_t(w) * 4) png_error(png, "unexpected pixel layout");
    image = Image(int(w), int(h));
    for (int pass = 0; pass < passes; pass++)
        for (png_uint_32 y = 0; y < h; y++) png_read_row(png, image.At(0, int(h - 1 - y)), nullptr);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

#endif  // ABINITIO_STB_IMAGES_ONLY

// Whether stb would take bytes for a JPEG: it skips any run of 0xFF fill bytes before the start
// marker 0xD8, so "FF FF D8" is one for stb (though not for libjpeg, which says so in words).
bool LooksLikeJpeg(const std::string &bytes) {
    size_t i = 0;
    while (i < bytes.size() && (unsigned char)bytes[i] == 0xFF) i++;
    return i > 0 && i < bytes.size() && (unsigned char)bytes[i] == 0xD8;
}

// The name of a format stb reads but ReadImage does not (GIF, PSD, HDR, PIC, PNM), or null: textures
// come as PNG, JPEG, BMP or TGA, and each further decoder is more code for a hostile file to reach.
const char *RefusedFormat(const std::string &bytes) {
    static const std::pair<const char *, const char *> signatures[] = {{"GIF8", "GIF"},
                                                                       {"8BPS", "PSD"},
                                                                       {"#?RADIANCE", "HDR"},
                                                                       {"#?RGBE", "HDR"},
                                                                       {"\x53\x80\xF6\x34", "PIC"},
                                                                       {"P5", "PNM"},
                                                                       {"P6", "PNM"}};
    for (auto [signature, name] : signatures)
        if (bytes.compare(0, std::strlen(signature), signature) == 0) return name;
    return nullptr;
}

// Decodes BMP and TGA with stb into bottom-up RGBA; false with *why.
bool DecodeWithStb(const std::string &bytes, Image &image, std::string &why) {
    if (bytes.size() > size_t(INT32_MAX)) return why = "the file is too large", false;
    if (const char *format = RefusedFormat(bytes))
        return why = std::string("it is a ") + format + " image (PNG, JPEG, BMP and TGA are read)", false;
    auto *buffer = reinterpret_cast<const stbi_uc *>(bytes.data());
    int w = 0, h = 0, n = 0;
    if (!stbi_info_from_memory(buffer, int(bytes.size()), &w, &h, &n))
        return why = DecodeFailureInWords(stbi_failure_reason()), false;
    why = SizeProblem(w, h);
    if (!why.empty()) return false;
    // stb's BMPs are uncompressed (8 pixels a byte at most), TGA's run-length packets hold at most
    // 128 pixels in 2 bytes: a header declaring more would have a tiny file decode into up to 256 MB
    why = BytesProblem(w, h, bytes.size(), 64);
    if (!why.empty()) return false;
    uint8_t *data = stbi_load_from_memory(buffer, int(bytes.size()), &w, &h, &n, 4);
    if (!data) return why = DecodeFailureInWords(stbi_failure_reason()), false;
    image = Image(w, h);
    size_t row = size_t(w) * 4;
    for (int y = 0; y < h; y++) std::memcpy(&image.pixels[(h - 1 - y) * row], data + y * row, row);
    stbi_image_free(data);
    return true;
}

}  // namespace

bool ReadImage(const std::string &path, Image &image, std::string *error) {
    // The file is read first (refusing a folder, FIFO or device without blocking), then decoded from
    // memory, so no decoder opens anything itself. JPEG and PNG, the formats of most hostile files,
    // go to libjpeg-turbo and libpng, which are maintained for such input; stb reads BMP and TGA.
    std::string bytes;
    std::string why;
    if (!ReadTextFile(path, bytes, &why, kMaxImageFileBytes)) {
        if (error) *error = "cannot read image " + why;
        return false;
    }
    bool ok = false;
    if (bytes.empty()) {
        why = "the file is empty";
#ifndef ABINITIO_STB_IMAGES_ONLY
    } else if (LooksLikeJpeg(bytes)) {
        Image decoded;
        ok = DecodeJpeg(bytes, decoded, why);
        if (ok) image = std::move(decoded);
    } else if (bytes.compare(0, 8, "\x89PNG\r\n\x1A\n", 8) == 0) {
        Image decoded;
        ok = DecodePng(bytes, decoded, why);
        if (ok) image = std::move(decoded);
#endif
    } else {
        ok = DecodeWithStb(bytes, image, why);
    }
    if (!ok && error) *error = "cannot read image " + path + ": " + why;
    return ok;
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

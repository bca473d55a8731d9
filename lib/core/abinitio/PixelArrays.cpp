// PixelArrays.cpp: the record of pixel arrays handed out, and the book's GetNormals forms.
#include "abinitio/PixelArrays.h"

#include <cstdio>
#include <mutex>
#include <string>
#include <unordered_map>

#include "abinitio/Image.h"
#include "abinitio/VecMat.h"

namespace abinitio {

namespace {

// Arrays by address; guarded because a program may make textures from several threads.
std::mutex &RecordMutex() {
    static std::mutex mutex;
    return mutex;
}
std::unordered_map<const unsigned char *, PixelArrayInfo> &Records() {
    static std::unordered_map<const unsigned char *, PixelArrayInfo> records;
    return records;
}

}  // namespace

// Replaces any record at the address: the old array was freed if the address came back.
void RememberPixelArray(const unsigned char *pixels, int width, int height, int channels) {
    if (!pixels) return;
    std::lock_guard<std::mutex> lock(RecordMutex());
    Records()[pixels] = {width, height, channels};
}

// Looks the address up.
bool PixelArraySize(const unsigned char *pixels, PixelArrayInfo &info) {
    std::lock_guard<std::mutex> lock(RecordMutex());
    auto it = Records().find(pixels);
    if (it == Records().end()) return false;
    info = it->second;
    return true;
}

// Erases the record.
void ForgetPixelArray(const unsigned char *pixels) {
    std::lock_guard<std::mutex> lock(RecordMutex());
    Records().erase(pixels);
}

namespace {

// The loop of sec. 14.1 (with 2.f/width: the printed integer 2/imgWidth would be 0); output rows bottom
// up, from depth rows top down (topRowFirst, as stbi_load gives them) or bottom up.
unsigned char *MakeNormals(const unsigned char *depthPixels, int width, int height, int channels,
                           float depthIncline, bool topRowFirst) {
    if (!depthPixels || width <= 0 || height <= 0 || channels < 1 || channels > 4) {
        std::fprintf(stderr, "GetNormals: no pixels or a bad size (%d x %d, %d channels)\n", width, height,
                     channels);
        return nullptr;
    }
    auto z = [&](int i, int j) {
        size_t row = topRowFirst ? height - 1 - j : j;
        return depthIncline * depthPixels[(row * width + i) * channels] / 255.f;
    };
    unsigned char *normalPixels = new unsigned char[size_t(width) * height * 3];
    unsigned char *n = normalPixels;
    for (int j = 0; j < height; j++)
        for (int i = 0; i < width; i++) {
            int i1 = i > 0 ? i - 1 : i, i2 = i < width - 1 ? i + 1 : i;
            int j1 = j > 0 ? j - 1 : j, j2 = j < height - 1 ? j + 1 : j;
            vec3 vx(float(i2 - i1) * (2.f / width), 0, z(i2, j) - z(i1, j));
            vec3 vy(0, float(j2 - j1) * (2.f / height), z(i, j2) - z(i, j1));
            vec3 v = normalize(cross(vx, vy));  // v.z > 0: a height field does not overhang
            *n++ = static_cast<unsigned char>(127.5f * (v.x + 1));
            *n++ = static_cast<unsigned char>(127.5f * (v.y + 1));
            *n++ = static_cast<unsigned char>(255.f * v.z);
        }
    RememberPixelArray(normalPixels, width, height, 3);
    return normalPixels;
}

}  // namespace

// Depth pixels as stbi_load gives them (top row first); normals bottom row first, as textures take them.
unsigned char *GetNormals(const unsigned char *depthPixels, int width, int height, int channels,
                          float depthIncline) {
    return MakeNormals(depthPixels, width, height, channels, depthIncline, true);
}

// Reads the file as RGBA (bottom row first) and converts its red channel.
unsigned char *GetNormals(const char *depthFilename, int *width, int *height, float depthIncline) {
    Image depth;
    std::string error;
    if (!depthFilename || !ReadImage(depthFilename, depth, &error)) {
        std::fprintf(stderr, "GetNormals: %s\n", depthFilename ? error.c_str() : "no file name");
        return nullptr;
    }
    if (width) *width = depth.width;
    if (height) *height = depth.height;
    return MakeNormals(depth.pixels.data(), depth.width, depth.height, 4, depthIncline, false);
}

}  // namespace abinitio

// TextureNames.cpp: the book's LoadTexture forms, over the library's Texture (which is released).
#include "abinitio/TextureNames.h"

#include <cstdio>

#include "abinitio/PixelArrays.h"
#include "abinitio/Texture.h"

namespace abinitio::book {

// The strict reader, so a missing file gives 0 (not the default checkerboard).
GLuint LoadTexture(const std::string &filename, int unit, bool mipmap) {
    Texture texture;
    std::string error;
    if (!ReadTexture(filename, texture, unit, mipmap, &error)) {
        std::fprintf(stderr, "LoadTexture: %s\n", error.c_str());
        return 0;
    }
    return texture.Release();
}

// Looks the array's size up in the library's record.
GLuint LoadTexture(const unsigned char *pixels, int unit, bool mipmap) {
    PixelArrayInfo info;
    if (!pixels || !PixelArraySize(pixels, info)) {
        std::fprintf(stderr,
                     "LoadTexture(pixels, unit): the library did not make this pixel array (as GetNormals "
                     "does), so its size is unknown; pass width, height and channels\n");
        return 0;
    }
    return LoadTexture(pixels, info.width, info.height, info.channels, unit, mipmap);
}

// The library's LoadTexture (it reports bad arguments), released to the caller.
GLuint LoadTexture(const unsigned char *pixels, int width, int height, int channels, int unit, bool mipmap) {
    return abinitio::LoadTexture(pixels, width, height, channels, unit, mipmap).Release();
}

}  // namespace abinitio::book

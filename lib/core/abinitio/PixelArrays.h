// PixelArrays.h: the book's raw pixel arrays (sec. 14.1, 15.6): `unsigned char *` of width x height
// tightly packed pixels that the caller frees with delete[], and the book's GetNormals forms that make
// them. The library remembers the size of every array it hands out, so the book's
// `LoadTexture(normalPixels, normalUnit)` (Misc.h) needs no width or height. CPU only: no OpenGL here.
#pragma once

namespace abinitio {

// The size and channel count of a pixel array the library made.
struct PixelArrayInfo {
    int width = 0, height = 0, channels = 0;
};

// Records (replacing any earlier record at the same address) that pixels holds width x height pixels
// of channels bytes each, for PixelArraySize.
void RememberPixelArray(const unsigned char *pixels, int width, int height, int channels);
// The recorded size of pixels; false if the library did not make it (or it was forgotten).
bool PixelArraySize(const unsigned char *pixels, PixelArrayInfo &info);
// Drops the record (call before delete[] if the address may be handed to LoadTexture again).
void ForgetPixelArray(const unsigned char *pixels);

// The book's GetNormals(depthPixels, w, h) (sec. 15.6): the normal map of a height map of width x height
// pixels of `channels` bytes (3 as the book's sec. 14.1 code reads them; the height is the first byte)
// with the top row first, as the book's stbi_load gives them. Central differences inside, one-sided at
// the edges, over the canonical square (-1,-1)..(1,1) with heights 0..1 scaled by depthIncline, y up
// the image. Each normal is 3 bytes as in sec. 14.1: red = 127.5 (x + 1), green = 127.5 (y + 1),
// blue = 255 z (the book's BumpNormal decodes them). The rows come out bottom row first, as textures
// take pixels, so LoadTexture(normalPixels, unit) lies the same way up as LoadTexture(filename, unit)
// of the matching texture file (sec. 15.6's paired depth and texture maps). Returns new[]-allocated
// width*height*3 bytes that the caller frees with delete[], or null (with a message on stderr) if the
// arguments are unusable.
unsigned char *GetNormals(const unsigned char *depthPixels, int width, int height, int channels = 3,
                          float depthIncline = 1);
// The book's GetNormals(filename) (sec. 14.1): the normal map of a height-map file (PNG, JPEG, TGA,
// BMP; bottom row first, as textures take it), as above; width and height (optional) get its size.
// Null, with a message naming the file on stderr, if it cannot be read.
unsigned char *GetNormals(const char *depthFilename, int *width = nullptr, int *height = nullptr,
                          float depthIncline = 1);

}  // namespace abinitio

// ImageOps.h: images made on the CPU — procedural defaults (checkerboard, noise height field), so every
// demo has a built-in asset, and GetNormals, the height map to normal map conversion of sec. 14.1.
// CPU only: no OpenGL here. Images are RGBA8 with rows bottom-up (see Image.h).
#pragma once
#include <cstdint>
#include <string>

#include "abinitio/Image.h"
#include "abinitio/VecMat.h"

namespace abinitio {

// A size x size checkerboard of squares x squares squares; the lower-left square is color1.
// Colours are 0..1; squares that do not divide size evenly are as even as integer pixels allow.
Image Checkerboard(int size = 256, int squares = 8, vec3 color1 = vec3(1, 1, 1), vec3 color2 = vec3(0, 0, 0));

// A grey size x size height field of fractal value noise (heights 0..1 as grey 0..255), the same for
// the same arguments. cells: lattice cells across at the coarsest octave; each further octave doubles
// them at half the amplitude. It tiles (wraps left-right and top-bottom), so GL_REPEAT shows no seam.
Image NoiseHeightField(int size = 256, int cells = 8, int octaves = 4, uint32_t seed = 1);

// Height of pixel (x, y) in 0..1: the mean of its red, green and blue.
float Height(const Image &heightMap, int x, int y);

// The normal map of a height map (sec. 14.1): central differences inside, one-sided at the edges,
// over the canonical square (-1,-1)..(1,1) with heights 0..1 scaled by depthIncline. Each normal n is
// stored as RGB = 255 (n + 1) / 2, alpha 255; a flat map gives (128, 128, 255).
Image GetNormals(const Image &heightMap, float depthIncline = 1);
// As above, from a height-map file; false with *error (naming the file) if it cannot be read.
bool GetNormals(const std::string &heightFile, Image &normals, float depthIncline = 1,
                std::string *error = nullptr);

// The unit normal stored in pixel rgb of a normal map (the inverse of GetNormals' encoding).
vec3 DecodeNormal(const uint8_t *rgb);

}  // namespace abinitio

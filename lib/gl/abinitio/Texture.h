// Texture.h: 2D textures from files, images or raw pixels (sec. 12.4, mipmaps sec. 13.7), and where
// the project's assets (fonts, default images) are found at run time.
// Each texture is made on a texture unit and left bound there, as the book's LoadTexture does;
// it repeats (GL_REPEAT) and filters with GL_LINEAR_MIPMAP_LINEAR when mipmapped, GL_LINEAR otherwise.
// Keep the returned Texture alive while it is in use: it deletes the GL texture when destroyed
// (so `GLuint name = LoadTexture(...)` would keep a name whose texture is already gone).
#pragma once
#include <cstdint>
#include <string>

#include "abinitio/Assets.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Image.h"

namespace abinitio {

// A texture of width x height tightly packed 8-bit pixels (rows bottom-up) of 1 (grey), 2 (grey and
// alpha), 3 (RGB) or 4 (RGBA) channels; grey reads back as (g, g, g, 1) in shaders. An empty Texture
// (with a message on stderr) if the arguments are unusable or larger than GL_MAX_TEXTURE_SIZE.
[[nodiscard]] Texture LoadTexture(const uint8_t *pixels, int width, int height, int channels, int unit = 0,
                                  bool mipmap = true);
// Fills level 0 of the texture bound to GL_TEXTURE_2D on the active unit with width x height tightly
// packed 8-bit texels of the format (GL_RED, GL_RG, GL_RGB, GL_RGBA), rows bottom-up: the unpack
// alignment is 1 and no GL_PIXEL_UNPACK_BUFFER is bound while it reads them (both put back after).
void UploadTexels(GLint internalFormat, int width, int height, GLenum format, const void *texels);
// A texture of an RGBA image.
[[nodiscard]] Texture LoadTexture(const Image &image, int unit = 0, bool mipmap = true);
// A texture read from a PNG, JPEG, TGA or BMP file. If the file is missing or malformed the message
// (naming the file) goes to *error, or to stderr when error is null, and the default checkerboard is
// returned instead, so a demo always has something to show; *error is cleared on success.
[[nodiscard]] Texture LoadTexture(const std::string &file, int unit = 0, bool mipmap = true,
                                  std::string *error = nullptr);
// The strict form: false with *error (texture unchanged) if the file cannot be read; width and height
// (optional) get the image size.
bool ReadTexture(const std::string &file, Texture &texture, int unit = 0, bool mipmap = true,
                 std::string *error = nullptr, int *width = nullptr, int *height = nullptr);
// The built-in default asset: a 256 x 256 light and dark grey checkerboard of 8 x 8 squares.
[[nodiscard]] Texture DefaultTexture(int unit = 0, bool mipmap = true);

}  // namespace abinitio

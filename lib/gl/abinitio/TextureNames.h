// TextureNames.h: the book's LoadTexture forms (sec. 12.4, 13.8, 15.6), which return a bare GL texture
// name that the caller owns (`GLuint textureName = LoadTexture(filename, textureUnit)`), where the
// library's own LoadTexture (Texture.h) returns a Texture that deletes itself. They are in namespace
// book so that calls inside namespace abinitio keep finding the RAII forms; the book's Misc.h puts
// these, and only these, in the global namespace. The texture is made on `unit`, left bound there,
// repeats, and is mipmapped unless mipmap is false (sec. 13.8: "LoadTexture can be passed mipmap false").
#pragma once
#include <epoxy/gl.h>

#include <string>

namespace abinitio::book {

// Reads a PNG, JPEG, TGA or BMP file; 0, with a message naming the file on stderr, if it cannot.
GLuint LoadTexture(const std::string &filename, int unit = 0, bool mipmap = true);
// A pixel array that the library made, e.g. by GetNormals (PixelArrays.h), whose size it knows
// (sec. 15.6: `normalName = LoadTexture(normalPixels, normalUnit)`); 0 with a message for any other.
GLuint LoadTexture(const unsigned char *pixels, int unit = 0, bool mipmap = true);
// Width x height tightly packed pixels of 1 to 4 channels, rows bottom-up; 0 with a message if unusable.
GLuint LoadTexture(const unsigned char *pixels, int width, int height, int channels, int unit = 0,
                   bool mipmap = true);

}  // namespace abinitio::book

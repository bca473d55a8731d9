#include "abinitio/Texture.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "abinitio/ImageOps.h"

namespace abinitio {

// Rows of 1- and 3-channel images need not be 4-byte multiples (the default alignment would skew them),
// and a pixel unpack buffer the caller left bound would turn the pointer into an offset into it.
void UploadTexels(GLint internalFormat, int width, int height, GLenum format, const void *texels) {
    GLint alignment = 4, unpackBuffer = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpackBuffer);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (unpackBuffer) glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, width, height, 0, format, GL_UNSIGNED_BYTE, texels);
    if (unpackBuffer) glBindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(unpackBuffer));
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
}

Texture LoadTexture(const uint8_t *pixels, int width, int height, int channels, int unit, bool mipmap) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (!pixels || width <= 0 || height <= 0 || channels < 1 || channels > 4 || width > maxSize ||
        height > maxSize) {
        std::fprintf(stderr, "LoadTexture: cannot make a %dx%d texture of %d channels (GL limit %d)\n", width,
                     height, channels, int(maxSize));
        return Texture();
    }
    static const GLenum formats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    static const GLenum internalFormats[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
    Texture texture;
    texture.Create();
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, texture);
    UploadTexels(GLint(internalFormats[channels - 1]), width, height, formats[channels - 1], pixels);
    // Grey (and grey-alpha) images read as grey in shaders, not as red.
    if (channels <= 2) {
        GLint swizzle[] = {GL_RED, GL_RED, GL_RED, channels == 1 ? GL_ONE : GL_GREEN};
        glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    if (mipmap) glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mipmap ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return texture;
}

Texture LoadTexture(const Image &image, int unit, bool mipmap) {
    return LoadTexture(image.pixels.data(), image.width, image.height, 4, unit, mipmap);
}

bool ReadTexture(const std::string &file, Texture &texture, int unit, bool mipmap, std::string *error,
                 int *width, int *height) {
    Image image;
    if (!ReadImage(file, image, error)) return false;
    Texture made = LoadTexture(image, unit, mipmap);
    if (!made) {
        if (error)
            *error = "cannot make a texture of " + file + " (" + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + ", larger than this GL allows?)";
        return false;
    }
    texture = std::move(made);
    if (width) *width = image.width;
    if (height) *height = image.height;
    return true;
}

Texture LoadTexture(const std::string &file, int unit, bool mipmap, std::string *error) {
    Texture texture;
    std::string message;
    if (ReadTexture(file, texture, unit, mipmap, &message)) {
        if (error) error->clear();
        return texture;
    }
    message += "; using the default checkerboard";
    if (error)
        *error = message;
    else
        std::fprintf(stderr, "LoadTexture: %s\n", message.c_str());
    return DefaultTexture(unit, mipmap);
}

Texture DefaultTexture(int unit, bool mipmap) {
    return LoadTexture(Checkerboard(256, 8, vec3(.85f, .85f, .85f), vec3(.35f, .35f, .35f)), unit, mipmap);
}

}  // namespace abinitio

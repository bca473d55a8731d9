// Misc.h: the book's images and textures (ch. 12, 14, 15): LoadTexture returning a GL texture name the
// caller owns, from a file or from a pixel array the library made; GetNormals from a depth file or from
// depth pixels (returning pixels the caller frees with delete[]); without the abinitio:: prefix.
// The library's RAII LoadTexture (returning a Texture) stays abinitio::LoadTexture.
#pragma once
#include "GLXtras.h"
#include "abinitio/Image.h"
#include "abinitio/ImageOps.h"
#include "abinitio/PixelArrays.h"
#include "abinitio/Texture.h"
#include "abinitio/TextureNames.h"

// The book's Misc.h depends on STB_Image.h (sec. 12.4), and sec. 15.6 calls stbi_load itself; the
// library compiles its implementation, so including the header is enough.
#if __has_include(<stb_image.h>)
#include <stb_image.h>
#elif __has_include(<stb/stb_image.h>)
#include <stb/stb_image.h>
#endif

using abinitio::ForgetPixelArray;
using abinitio::GetNormals;
using abinitio::ReadTexture;
using abinitio::book::LoadTexture;

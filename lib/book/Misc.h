// Misc.h: the book's images and textures (ch. 12, 14): reading images, LoadTexture, GetNormals;
// without the abinitio:: prefix.
#pragma once
#include "GLXtras.h"
#include "abinitio/Image.h"
#include "abinitio/ImageOps.h"
#include "abinitio/Texture.h"

using abinitio::GetNormals;
using abinitio::ReadTexture;

// Text.h: the book's text rendering (ch. 17): RenderText with FreeType glyphs; without the
// abinitio:: prefix.
#pragma once
#include "GLXtras.h"
#include "abinitio/Text.h"

using abinitio::RenderText;
using abinitio::TextWidth;

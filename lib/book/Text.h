// Text.h: the book's text rendering (ch. 17): SetCharacterSet, and RenderText with FreeType glyphs,
// including the book's RenderText(text, x, y, color, size, mat4); without the abinitio:: prefix.
#pragma once
#include "GLXtras.h"
#include "abinitio/Text.h"

using abinitio::RenderText;
using abinitio::SetCharacterSet;
using abinitio::TextWidth;

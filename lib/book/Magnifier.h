// Magnifier.h: the book's pixel magnifier (ch. 13), for looking at aliasing; without the
// abinitio:: prefix.
#pragma once
#include "GLXtras.h"
#include "abinitio/Magnifier.h"

using abinitio::Magnifier;

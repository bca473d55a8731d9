// Numbers.h: the book's numbers drawn beside 3D points (sec. 12.7); without the abinitio:: prefix.
#pragma once
#include "Text.h"

using abinitio::Number;

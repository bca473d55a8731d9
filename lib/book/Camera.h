// Camera.h: the book's camera (sec. 8.3): mouse-driven rotation, translation and zoom, giving the
// modelview and perspective matrices; without the abinitio:: prefix.
#pragma once
#include "abinitio/Camera.h"
#include "VecMat.h"

using abinitio::Camera;
using abinitio::ScreenMode;
using abinitio::ScreenPoint;

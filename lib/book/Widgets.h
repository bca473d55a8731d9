// Widgets.h: the book's screen-space helpers (ch. 11): MouseOver, Mover, ScreenLine; without the
// abinitio:: prefix.
#pragma once
#include "abinitio/Widgets.h"
#include "VecMat.h"

using abinitio::LinePlaneIntersect;
using abinitio::MouseOver;
using abinitio::Mover;
using abinitio::ScreenD;
using abinitio::ScreenDSq;
using abinitio::ScreenLine;
using abinitio::ScreenRay;

// Draw.h: the book's immediate drawing of points, lines, disks, quads and arrows (ch. 11); without
// the abinitio:: prefix.
#pragma once
#include "GLXtras.h"
#include "abinitio/Draw.h"

using abinitio::Arrow;
using abinitio::ArrowV;
using abinitio::Disk;
using abinitio::Line;
using abinitio::LineStrip;
using abinitio::Quad;
using abinitio::ScreenMode;
using abinitio::Triangle;
using abinitio::UseDrawShader;

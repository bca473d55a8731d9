// Bezier.h: the book's Bezier curves and patches (ch. 16, 18); without the abinitio:: prefix.
#pragma once
#include "VecMat.h"
#include "abinitio/Bezier.h"
#include "abinitio/BezierPatch.h"

using abinitio::Bezier;
using abinitio::BezierPatch;
using abinitio::CoonsPatch;

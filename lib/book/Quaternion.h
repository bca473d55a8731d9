// Quaternion.h: the book's quaternions (ch. 21-22): conversion to and from matrices, Slerp; without
// the abinitio:: prefix. The library's Frame stays abinitio::Frame (the reader writes one, 22.2).
#pragma once
#include "VecMat.h"
#include "abinitio/Quaternion.h"

using abinitio::Quaternion;
using abinitio::Slerp;

// Arcball.h: the book's arcball (ch. 21): rotation by dragging on a virtual sphere; without the
// abinitio:: prefix.
#pragma once
#include "Quaternion.h"
#include "abinitio/Arcball.h"

using abinitio::Arcball;

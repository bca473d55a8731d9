// PatchViews.h: the views the Bézier patch demos (ch18 bezier-patch, ch19 tess-patch, teapot,
// bezier-lod) look through, in one place, so that their probes project what they draw.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::patch_views {

// The default patch seen from below and in front: the Camera's rotation (degrees) and translation.
inline const vec3 kPatchRotation(-55, 0, 0), kPatchTranslation(0, -.3f, -4.5f);
// The teapot in a three-quarter view.
inline const vec3 kTeapotRotation(20, -30, 0), kTeapotTranslation(0, 0, -6);

}  // namespace abinitio::kit::patch_views

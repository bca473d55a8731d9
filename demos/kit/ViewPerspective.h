// ViewPerspective.h: the perspective of the demos that place their scene with a view matrix of
// their own (arcball, arcball-meshes, euler-vs-quaternion, animate, articulation, keyframes), in
// one place, so that their probes project points as they do.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit {

// A 30-degree vertical field of view for this aspect ratio (width / height), near .1, far 100.
inline mat4 ViewPerspective(float aspect) { return Perspective(30, aspect, .1f, 100); }

}  // namespace abinitio::kit

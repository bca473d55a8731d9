// MipmapScene.h: the mipmap demo's sky colour (secs 13.4-13.7) in one place, so its probes tell the sky
// from the textured ground.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::mipmap_scene {

// A pale blue, the clear colour and the seams between the panels.
inline const vec3 kSky(.45f, .6f, .8f);

}  // namespace abinitio::kit::mipmap_scene

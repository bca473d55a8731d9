// TessScenes.h: the views the tessellation demos of chapter 19 (tess-curve, tess-shapes,
// tess-sphere, tess-terrain) start from, tess-curve's curve and tess-mesh's displacement, in one
// place, so that their probes project what they draw. (tess-patch, teapot and bezier-lod look
// through kit/PatchViews.h, tess-mesh through the mesh demo's view, kit/MeshScene.h.)
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::tess_scenes {

// tess-curve (sec 19.4): the curve head on, 6 units away.
inline Camera CurveCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(0, 0, 0), vec3(0, 0, -6), 30);
}
// tess-curve's control points at the start (the Bézier curve it tessellates).
inline const vec3 kCurvePoints[4] = {{-1.2f, -.6f, 0}, {-.6f, .9f, .3f}, {.7f, .8f, -.3f}, {1.1f, -.5f, 0}};
// tess-shapes (sec 19.2): tilted 25 degrees about x, 6.8 units away.
inline Camera ShapesCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(25, 0, 0), vec3(0, 0, -6.8f), 30);
}
// tess-sphere (sec 19.2): head on, 5 units away.
inline Camera SphereCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(0, 0, 0), vec3(0, 0, -5), 30);
}
// tess-terrain (sec 19.1): the ground seen from in front and above, 4.8 units away.
inline Camera TerrainCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(-55, 0, 0), vec3(0, .1f, -4.8f), 30);
}
// tess-mesh's default displacement along the normals for height 1 (world units).
constexpr float kMeshDisplacement = .06f;

}  // namespace abinitio::kit::tess_scenes

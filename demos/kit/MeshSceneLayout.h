// MeshSceneLayout.h: where mesh-scene (exercise 15.7) places its three meshes and its camera at
// the start, in one place, so its probes find (and drag) each mesh where it is drawn.
#pragma once
#include "abinitio/Camera.h"

namespace abinitio::kit::mesh_scene_layout {

constexpr float kScale = .55f;    // each mesh fits in +/-1 and is placed at this scale
constexpr float kSpacing = 1.2f;  // world units between neighbouring meshes' centres, along x
// Each start mesh's turn about y in degrees, so they read as separate objects.
inline const float kTurns[3] = {150, 120, 210};

// Where start mesh i (0, 1, 2: left to right) stands in the world.
inline vec3 StartPlace(int i) { return vec3(kSpacing * float(i - 1), 0, 0); }
// Start mesh i's toWorld: placed, turned, scaled.
inline mat4 StartToWorld(int i) { return Translate(StartPlace(i)) * RotateY(kTurns[i]) * Scale(kScale); }
// The camera: 12 degrees about x, 7.5 units back, a 30-degree field of view.
inline Camera StartCamera(int width = 1, int height = 1) {
    return Camera(width, height, vec3(12, 0, 0), vec3(0, 0, -7.5f), 30);
}

}  // namespace abinitio::kit::mesh_scene_layout

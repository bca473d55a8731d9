// CameraControl.h: the demos' mouse routing, written once. A drag turns the Camera (shift or the
// right button: translates), the wheel dollies it (shift: rolls); with a Mover beside it, a
// left-button press on a picked point drags that point instead, and the wheel moves the selected
// point. The handlers pass their arguments straight on:
//
//   void MouseButton(float x, float y, int button, bool down, int mods) override {
//       CameraButton(camera, x, y, button, down, mods);
//   }
//
// Chapter 8's demo (demos/ch08_cube_camera.cpp) writes this routing out, since it is what it teaches.
// CPU only: no OpenGL here.
#pragma once
#include "abinitio/Camera.h"
#include "abinitio/Widgets.h"

namespace abinitio {

// A press starts the camera's drag (shift or the right button: translating), a release ends it.
void CameraButton(Camera &camera, float x, float y, int button, bool down, int mods);
// Continues the camera's drag while a button is down (shift: translating from here on).
void CameraMove(Camera &camera, float x, float y, int mods);
// Dollies the camera (shift: rolls it).
void CameraWheel(Camera &camera, float spin, int mods);

// A left-button press on picked (the point under the cursor, or nullptr) grabs it with the mover;
// any other press deselects the mover's point and starts the camera's drag; a release ends both
// drags. width x height is the framebuffer the mouse is in.
void MoverOrCameraButton(Mover &mover, Camera &camera, vec3 *picked, float x, float y, int button, bool down,
                         int mods, int width, int height);
// Drags the mover's point while it holds one, else the camera; true when the point moved.
bool MoverOrCameraMove(Mover &mover, Camera &camera, float x, float y, int mods, int width, int height);
// Moves the selected point along the line of sight when there is one, else dollies the camera.
void MoverOrCameraWheel(Mover &mover, Camera &camera, float spin, int mods);

}  // namespace abinitio

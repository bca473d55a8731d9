// Camera.h: the book's camera (sec. 8.3): mouse-driven rotation, translation and zoom, giving the
// modelview and perspective matrices; without the abinitio:: prefix.
#pragma once
#include "VecMat.h"
#include "abinitio/Camera.h"

using abinitio::ScreenMode;
using abinitio::ScreenPoint;

// The book's Camera: abinitio::Camera, except that its mouse calls take y-down positions by default
// ("the y-inversion described in sec. 6.6 is (by default) performed by the Camera class", sec. 8.3):
// the GLFW cursor positions the book's callbacks pass. Give the size in the units of those positions,
// window coordinates, as the book does (Camera camera(winWidth/2, winHeight, ...)): the camera needs
// only ratios, so it then turns the same at any content scale. invertVertical = false takes y up.
class Camera : public abinitio::Camera {
public:
    Camera(int scrnW, int scrnH, vec3 rotDeg = vec3(0, 0, 0), vec3 tran = vec3(0, 0, -5), float fov = 30,
           float nearDist = .001f, float farDist = 500, bool invertVertical = true)
        : abinitio::Camera(scrnW, scrnH, rotDeg, tran, fov, nearDist, farDist, invertVertical) {}
};

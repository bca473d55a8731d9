// Camera.h: the mouse-driven view of sec. 8.2 "A Camera Class" (arcball rotation with a level horizon,
// translation, dolly, perspective), plus helpers between world, pixel and NDC coordinates.
// Mouse coordinates are framebuffer pixels with the origin at the lower left (y up), as abinitio's
// events deliver them; pass invertVertical = true for y-down coordinates.
// Model: modelview = Translate(tran) * Translate(rotateCenter) * rot * Translate(-rotateCenter).
// CPU only: no OpenGL here.
#pragma once

#include "abinitio/Arcball.h"
#include "abinitio/VecMat.h"

namespace abinitio {

class Camera {
public:
    // Read by demos, written only through the methods below (kept current after every change).
    mat4 modelview, persp, fullview;  // fullview = persp * modelview
    bool down = false;                // a mouse button is down (rotating or translating)
    Arcball arcball;                  // rotation controller, centred on the framebuffer

    // Framebuffer size, initial rotation (degrees: x, then y, then z), translation, vertical field of view
    // (degrees), clip distances, and whether mouse y grows downward.
    Camera(int scrnW, int scrnH, vec3 rotDeg = vec3(0, 0, 0), vec3 tran = vec3(0, 0, -5), float fov = 30,
           float nearDist = .001f, float farDist = 500, bool invertVertical = false);

    // Starts a drag: plain rotates, shift translates in x, y (control is accepted and ignored).
    void MouseDown(float x, float y, bool shift = false, bool control = false);
    // As above; rightButton = true also makes the drag translate (right-button pan).
    void MouseDown(float x, float y, bool shift, bool control, bool rightButton);
    // Continues the drag; shift switches a rotating drag to translating from here on.
    void MouseDrag(float x, float y, bool shift = false);
    // Ends the drag.
    void MouseUp();
    // Wheel: dollies along the view's z by wheelSpeed per step; shift-wheel rolls about the view's z
    // by rollSpeed degrees per step.
    void MouseWheel(float spin, bool shift = false);

    // New framebuffer size: aspect, and arcball centred with radius min(w,h)/2 - ArcballMargin(w,h).
    void Resize(int scrnW, int scrnH);
    // Future rotations pivot about worldPoint; the view does not move.
    void SetRotateCenter(vec3 worldPoint);
    // Vertical field of view, degrees.
    void SetFOV(float deg);
    float GetFOV() const { return fov; }
    // Clip distances.
    void SetNearFar(float nearDist, float farDist);
    // World units per pixel of translation drag.
    void SetSpeed(float tranSpeed);
    // Eye position in world space.
    vec3 Position() const;
    // Replaces the view (rotation, scale and translation are read back from m).
    void SetModelview(const mat4 &m);
    // Aspect ratio width/height.
    float Aspect() const { return height > 0 ? float(width) / height : 1.f; }
    // Framebuffer size given to the constructor or Resize.
    int Width() const { return width; }
    int Height() const { return height; }
    // The parts of the model modelview = Translate(tran) * Translate(rc) * rot * Translate(-rc).
    vec3 GetTran() const { return tran; }
    mat4 GetRot() const { return rot; }
    vec3 GetRotateCenter() const { return rotateCenter; }
    // Tilt of the horizon in degrees (shift-wheel changes it; rotating drags keep it).
    float GetRoll() const { return roll; }
    // World units per pixel of translation drag.
    float GetSpeed() const { return tranSpeed; }
    // Pixels kept between the arcball and the nearer framebuffer edge (50, less on tiny framebuffers).
    static float ArcballMargin(int w, int h);

    float wheelSpeed = .1f;  // world units of dolly per wheel step
    float rollSpeed = 5;     // degrees of roll per shift-wheel step

private:
    int width = 0, height = 0;  // framebuffer, pixels
    float fov = 30, nearDist = .001f, farDist = 500;
    float tranSpeed = .005f;      // world units per pixel of translation drag
    bool invertVertical = false;  // mouse y grows downward
    mat4 rot;                     // rotation (upper 3x3 only), horizon level up to `roll`
    vec3 tran, rotateCenter;      // see the model above
    float roll = 0;               // horizon tilt, degrees
    vec2 mouseDown;               // where the current drag (re)started, y up
    vec3 tranDown;                // tran at that moment
    bool translating = false;     // the current drag translates rather than rotates
    // Mouse position in y-up pixels.
    vec2 Mouse(float x, float y) const { return {x, invertVertical ? height - y : y}; }
    // Starts (or restarts) the current drag at pixel m.
    void Anchor(vec2 m);
    // Rebuilds modelview, persp and fullview from the parts.
    void Update();
};

// Maps pixel coordinates (origin lower left) to NDC, for drawing 2-D overlays in pixel units.
mat4 ScreenMode(int width, int height);

// Pixel position (origin lower left) of world point p under fullview; zScreen (optional) gets NDC z.
vec2 ScreenPoint(vec3 p, const mat4 &fullview, int width, int height, float *zScreen = nullptr);

}  // namespace abinitio

// Arcball.h: the virtual-sphere rotation controller of chapter 21 (sec. 21.1-21.6).
// The mouse moves on a ball drawn about `center` with `radius` (pixels, y up). A drag rotates by the
// quaternion that carries the ball vector under the mouse-down point to the one under the mouse now.
// CPU only: no OpenGL here (a demo draws the ball itself if it wants to).
#pragma once

#include "abinitio/Quaternion.h"
#include "abinitio/VecMat.h"

namespace abinitio {

class Arcball {
public:
    vec2 center;       // ball centre in pixels
    float radius = 0;  // ball radius in pixels
    // A ball at the origin with zero radius; call SetCenter before use.
    Arcball() = default;
    // Places the ball on screen.
    void SetCenter(vec2 pixelCenter, float pixelRadius);
    // Unit vector from the ball's centre to the point under mouse: on the sphere inside, on the rim outside.
    vec3 BallV(vec2 mouse) const;
    // Starts a drag at (x, y); `start` is the matrix whose rotation the drag will modify.
    void Down(float x, float y, const mat4 &start);
    // Continues the drag: returns start's rotation pre-multiplied by the drag rotation (scale and
    // translation of start kept).
    mat4 Drag(float x, float y);
    // Ends the drag (the last rotation stays current).
    void Up();
    // The rotation of the current (or last) drag alone, from mouse-down to now.
    Quaternion GetQ() const { return qdrag; }
    // The current rotation matrix: drag rotation times start's rotation (no scale, no translation).
    mat4 Rotation() const;
    // True between Down and Up.
    bool Dragging() const { return dragging; }

private:
    vec3 downV{0, 0, 1};   // ball vector at mouse-down
    mat4 start;            // the matrix given to Down
    float startScale = 1;  // its uniform scale
    Quaternion qstart;     // its rotation
    Quaternion qdrag;      // rotation from downV to the ball vector under the mouse now
    bool dragging = false;
};

}  // namespace abinitio

// Arcball.h: the virtual-sphere rotation controller of chapter 21 (sec. 21.1-21.6).
// The mouse moves on a ball drawn about `center` with `radius` (pixels, y up). A drag rotates by the
// quaternion that carries the ball vector under the mouse-down point to the one under the mouse now.
// The book's forms (sec. 21.7, 22.2) are here too: member m (the matrix a drag turns), Down(x, y),
// MouseOverCenter, MouseInSphere, a Drag whose result is also the drag's quaternion, and Draw(fullview)
// (the one member that needs OpenGL: it is defined in lib/gl, ArcballDraw.cpp).
#pragma once
#include <vector>

#include "abinitio/Quaternion.h"
#include "abinitio/VecMat.h"

namespace abinitio {

// What a drag gives: the dragged matrix (the start matrix with its rotation turned by the drag, scale and
// translation kept) and the drag's rotation alone, from mouse-down to now, in view (screen) axes.
// It converts to either, so `m = arcball.Drag(x, y)` and the book's `Quaternion qRot = arcball.Drag(x, y)`
// (sec. 22.2) both read as written.
struct ArcballDrag {
    mat4 matrix;
    Quaternion rotation;
    operator mat4() const { return matrix; }
    operator Quaternion() const { return rotation; }
};

class Arcball {
public:
    vec2 center;       // ball centre in pixels
    float radius = 0;  // ball radius in pixels
    // The book's matrix pointer (sec. 21.7): if set, Down(x, y) starts from *m and Drag rewrites *m.
    mat4 *m = nullptr;
    // The book's mouse-down and current mouse positions (pixels), for the drawn arc; equal when idle.
    vec2 mouseDown, mouseMove;
    // A ball at the origin with zero radius; call SetCenter before use.
    Arcball() = default;
    // Places the ball on screen.
    void SetCenter(vec2 pixelCenter, float pixelRadius);
    // Unit vector from the ball's centre to the point under mouse: on the sphere inside, on the rim outside.
    vec3 BallV(vec2 mouse) const;
    // The drag's arc on the ball seen from the front: segments + 1 points (pixels) from the ball
    // vector under mouseDown to the one under mouseMove; what Draw and the demos draw.
    std::vector<vec2> DragArc(int segments) const;
    // Starts a drag at (x, y); `start` is the matrix whose rotation the drag will modify.
    void Down(float x, float y, const mat4 &start);
    // The book's form: starts a drag from *m (identity if m is null).
    void Down(float x, float y);
    // Continues the drag: the matrix is start's rotation pre-multiplied by the drag rotation (scale and
    // translation of start kept), and also written to *m if m is set; the quaternion is the drag's.
    ArcballDrag Drag(float x, float y);
    // True if (x, y) is within proximity pixels of the ball's centre (sec. 22.2: the Mover's spot).
    bool MouseOverCenter(float x, float y, float proximity = 12) const;
    // True if (x, y) is inside the ball's circle (sec. 21.7: `dot(dif, dif) < radius*radius`).
    bool MouseInSphere(float x, float y) const;
    // Draws the ball's outline and, during a drag, the arc from the mouse-down point to the mouse, in
    // pixels of the current viewport (sec. 21.7; fullview is unused there too). Needs abinitio_gl.
    void Draw(const mat4 &fullview) const;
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

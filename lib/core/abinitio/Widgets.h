// Widgets.h: the CPU side of chapter 11's widgets — picking (sec. 11.1: a pixel as a 3-D line,
// screen distances, MouseOver) and the Mover (sec. 11.2: drag a 3-D point in the plane through it
// perpendicular to the view). Pixels have the origin at the lower left (y up) and are measured in
// a w x h viewport that is passed in, never queried from OpenGL. No OpenGL here.
// Fixed against the original: ScreenRay starts at the eye (the original used the modelview's
// translation column, which is not the eye position), and no GLU is needed.
#pragma once

#include "abinitio/VecMat.h"

namespace abinitio {

// ---------------------------------------------------------------- picking (sec. 11.1)

// The world-space line that projects to pixel (xs, ys): p1 on the near plane, p2 on the far plane,
// found by unprojecting both through the inverse of persp*modelview (what gluUnProject did).
void ScreenLine(float xs, float ys, const mat4 &modelview, const mat4 &persp, int w, int h, vec3 &p1,
                vec3 &p2);

// The ray through pixel (xs, ys): origin at the eye (on the near plane for a parallel projection)
// and unit direction v pointing into the scene.
void ScreenRay(float xs, float ys, const mat4 &modelview, const mat4 &persp, int w, int h, vec3 &origin,
               vec3 &v);

// Squared pixel distance between (x, y) and the projection of p; a huge value when p is behind the eye.
float ScreenDSq(float x, float y, vec3 p, const mat4 &fullview, int w, int h);
// Pixel distance between (x, y) and the projection of p.
float ScreenD(float x, float y, vec3 p, const mat4 &fullview, int w, int h);

// True when the mouse is within proximity pixels of p's projection (and p is in front of the eye).
bool MouseOver(float x, float y, vec3 p, const mat4 &fullview, int w, int h, float proximity = 12);
// True when the mouse is within proximity pixels of the 2-D point p (both in pixels).
bool MouseOver(float x, float y, vec2 p, float proximity = 12);

// Where the line through a and b meets the plane through q with normal n; false if parallel.
bool LinePlaneIntersect(vec3 a, vec3 b, vec3 q, vec3 n, vec3 &hit);

// ---------------------------------------------------------------- Mover (sec. 11.2)

// Drags a 3-D point (or a matrix's origin) so that it follows the cursor in the plane through it
// perpendicular to the camera's view direction: its depth in the view stays constant.
// Down grabs it, Drag moves it while the button is down, Up ends the drag; the point stays
// selected after Up (so the wheel can still move it) until Unset or the next Down.
class Mover {
public:
    // Grabs *p at the mouse position (x, y) in a w x h viewport.
    void Down(vec3 *p, float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h);
    // Grabs the origin (translation column) of *t.
    void Down(mat4 *t, float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h);
    // Moves the grabbed point so it keeps its offset from the cursor; returns the displacement.
    vec3 Drag(float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h);
    // Moves the selected point along the line of sight through it (so it stays under the cursor):
    // each unit of spin moves it toward the eye by `wheelStep` of its distance (negative: away).
    vec3 Wheel(float spin, const mat4 &modelview);
    // Ends the drag (the point stays selected).
    void Up() { dragging = false; }
    // Forgets the selected point.
    void Unset();
    // True when a point is selected (and, if p is given, it is that one).
    bool IsSet(const void *p = nullptr) const;
    // True between Down and Up.
    bool IsDragging() const { return dragging; }
    // The selected point's current position (the origin of the transform, if one was grabbed).
    vec3 Point() const;

    float wheelStep = .05f;  // fraction of the eye distance moved per unit of wheel spin

private:
    // Starts a drag of the target just set: fixes the plane and the cursor offset.
    void Grab(float x, float y, const mat4 &modelview, const mat4 &persp, int w, int h);
    // Moves the target (point or matrix origin) to p.
    void Set(vec3 p);
    vec3 *point = nullptr;
    mat4 *transform = nullptr;
    bool dragging = false;
    vec3 planePoint;   // the point at Down: the plane it moves in passes through here
    vec3 planeNormal;  // the camera's view direction in world space at Down
    vec3 grabOffset;   // point minus where the cursor's line met the plane at Down
};

}  // namespace abinitio

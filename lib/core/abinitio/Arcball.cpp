// Arcball.cpp: virtual-sphere rotation (chapter 21.7), in this library's column-vector convention.
#include "abinitio/Arcball.h"

#include <algorithm>
#include <cmath>

namespace abinitio {

// Places the ball on screen.
void Arcball::SetCenter(vec2 pixelCenter, float pixelRadius) {
    center = pixelCenter;
    radius = pixelRadius;
}

// Unit vector from the ball's centre toward the mouse, lifted onto the sphere (z toward the viewer).
vec3 Arcball::BallV(vec2 mouse) const {
    vec2 dif = mouse - center;
    float d2 = dot(dif, dif), r2 = radius * radius;
    if (radius <= 0 || d2 == 0) return {0, 0, 1};
    // Outside the circle the point slides to the rim, so the rotation keeps following the mouse there.
    if (d2 >= r2) return vec3(dif / std::sqrt(d2), 0);
    return vec3(dif, std::sqrt(r2 - d2)) / radius;
}

// Remembers where the drag starts and the rotation and scale it starts from.
void Arcball::Down(float x, float y, const mat4 &m) {
    mouseDown = mouseMove = vec2(x, y);
    downV = BallV({x, y});
    start = m;
    startScale = MatrixScale(m);
    qstart = Quaternion(m);
    qdrag = Quaternion();
    dragging = true;
}

// The book's Down: the drag turns *m, or, without m, only gives its quaternion.
void Arcball::Down(float x, float y) { Down(x, y, this->m ? *this->m : mat4()); }

// The rotation carrying the down vector to the current one, applied (in view space) after start's.
ArcballDrag Arcball::Drag(float x, float y) {
    mouseMove = vec2(x, y);
    vec3 v1 = downV, v2 = BallV({x, y});
    vec3 axis = cross(v1, v2);
    // Parallel vectors: no rotation (and no axis to rotate about).
    if (dot(axis, axis) > 1e-12f) {
        float angle = std::acos(std::clamp(dot(v1, v2), -1.f, 1.f));
        qdrag = Quaternion(axis, angle);
    } else
        qdrag = Quaternion();
    mat4 dragged = start;
    (qdrag * qstart).Normalize().SetMatrix(dragged, startScale);
    if (this->m) *this->m = dragged;
    return {dragged, qdrag};
}

// Within proximity pixels of the centre.
bool Arcball::MouseOverCenter(float x, float y, float proximity) const {
    vec2 dif(x - center.x, y - center.y);
    return dot(dif, dif) < proximity * proximity;
}

// Inside the ball's circle.
bool Arcball::MouseInSphere(float x, float y) const {
    vec2 dif(x - center.x, y - center.y);
    return dot(dif, dif) < radius * radius;
}

// Ends the drag; GetQ and Rotation keep the last drag's result.
void Arcball::Up() {
    dragging = false;
    mouseDown = mouseMove = vec2();  // as the book's Up: no arc to draw
}

// Drag rotation times start rotation, as a pure rotation matrix.
mat4 Arcball::Rotation() const {
    Quaternion q = qdrag * qstart;
    return q.Normalize().GetMatrix();
}

// Interpolates the two ball vectors and puts each back on the ball (the midpoint of opposite vectors
// stays at the centre).
std::vector<vec2> Arcball::DragArc(int segments) const {
    vec3 v1 = BallV(mouseDown), v2 = BallV(mouseMove);
    std::vector<vec2> arc;
    for (int i = 0; i <= segments; i++) {
        float s = float(i) / segments;
        vec3 v = (1 - s) * v1 + s * v2;
        float len = length(v);
        if (len > 1e-6f) v = v / len;
        arc.push_back(center + radius * vec2(v.x, v.y));
    }
    return arc;
}

}  // namespace abinitio

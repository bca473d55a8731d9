// BookWidgets.cpp: the book's MouseOver and Mover forms, on the framework's, through BookMouse.
#include "Widgets.h"

namespace abinitio::book {

// Offsets and proximity are in cursor units; the framework's test is in framebuffer pixels.
bool MouseOver(double x, double y, const vec3 &p, const mat4 &fullview, int xCursorOffset, int yCursorOffset,
               float proximity) {
    int4 vp;
    vec2 s = CursorInViewport(x + xCursorOffset, y + yCursorOffset, &vp);
    float scale = ContentScale(CurrentWindowSizes());
    return abinitio::MouseOver(s.x, s.y, p, fullview, vp.i3, vp.i4, proximity * scale);
}

}  // namespace abinitio::book

// The cursor in viewport pixels, and the viewport's size, for the framework's form.
void Mover::Down(vec3 *p, double x, double y, const mat4 &modelview, const mat4 &persp) {
    int4 vp;
    vec2 s = abinitio::book::CursorInViewport(x, y, &vp);
    abinitio::Mover::Down(p, s.x, s.y, modelview, persp, vp.i3, vp.i4);
    pointAtDown = Point();
}

// As above, for a matrix's origin.
void Mover::Down(mat4 *t, double x, double y, const mat4 &modelview, const mat4 &persp) {
    int4 vp;
    vec2 s = abinitio::book::CursorInViewport(x, y, &vp);
    abinitio::Mover::Down(t, s.x, s.y, modelview, persp, vp.i3, vp.i4);
    pointAtDown = Point();
}

// As above; the book's Drag reports the change since mouse-down, not since the last Drag.
vec3 Mover::Drag(double x, double y, const mat4 &modelview, const mat4 &persp) {
    int4 vp;
    vec2 s = abinitio::book::CursorInViewport(x, y, &vp);
    abinitio::Mover::Drag(s.x, s.y, modelview, persp, vp.i3, vp.i4);
    return Point() - pointAtDown;
}

// ArcballDraw.cpp: Arcball::Draw (sec. 21.7), the one Arcball member that needs OpenGL, so it lives in
// abinitio_gl while the rest of the class stays in the GL-free core.
#include <cmath>

#include "abinitio/Arcball.h"
#include "abinitio/Draw.h"

namespace abinitio {

// The book's drawing, in pixels of the current viewport: the outer circle, and during a drag the arc
// on the sphere from the mouse-down vector to the current one (both in red, 2 pixels wide).
void Arcball::Draw(const mat4 &) const {
    if (radius <= 0) return;
    const vec3 red(1, 0, 0);
    UseDrawShader(ScreenMode());
    if (length(mouseDown - mouseMove) > 2) LineStrip(DragArc(23), red, 1, 2);
    vec3 p1(center.x + radius, center.y, 0);
    for (int i = 1; i <= 36; i++) {
        float a = 2 * 3.14159265f * (float(i) / 36);
        vec3 p2(center.x + radius * std::cos(a), center.y + radius * std::sin(a), 0);
        Line(p1, p2, 2, red);
        p1 = p2;
    }
}

}  // namespace abinitio

// ArcballArc.h — the drag arc of the chapter 21 arcball demos (sec. 21.7, Arcball::Draw), shared by
// `arcball` and `arcball-meshes`: during a drag, the great-circle arc on the virtual sphere from the
// mouse-down vector to the current one, seen from the front, with a dot at the down end and a ring
// at the mouse end, in pixels (ScreenMode) over the scene; each demo draws its own circle.
// Differs from the book: yellow, 3 pixels wide, ends marked (not red: the demos' red marks an axis).
#pragma once
#include <vector>

#include "abinitio/Arcball.h"
#include "abinitio/Draw.h"

namespace abinitio {

inline const vec3 arcballArcColor(1, .8f, 0);

// The arc of the arcball's current drag (nothing when it is not dragging), from its mouseDown and
// mouseMove; leaves the draw shader in ScreenMode.
inline void DrawArcballArc(const Arcball &arcball, int width, int height) {
    if (!arcball.Dragging()) return;
    UseDrawShader(ScreenMode(), width, height);
    vec2 c = arcball.center;
    float r = arcball.radius;
    vec3 v1 = arcball.BallV(arcball.mouseDown), v2 = arcball.BallV(arcball.mouseMove);
    std::vector<vec2> arc;
    for (int i = 0; i <= 32; i++) {
        float s = i / 32.f;
        vec3 v = (1 - s) * v1 + s * v2;
        float len = length(v);
        if (len > 1e-6f) v = v / len;  // opposite vectors: the midpoint stays at the centre
        arc.push_back(c + r * vec2(v.x, v.y));
    }
    LineStrip(arc, arcballArcColor, 1, 3);
    Disk(c + r * vec2(v1.x, v1.y), 10, arcballArcColor);
    Disk(c + r * vec2(v2.x, v2.y), 10, arcballArcColor, 1, true);
}

}  // namespace abinitio

// ArcballArc.h — the drag arc of the chapter 21 arcball demos (sec. 21.7, Arcball::Draw), shared by
// `arcball` and `arcball-meshes`: during a drag, the great-circle arc on the virtual sphere from the
// mouse-down vector to the current one, seen from the front, with a dot at the down end and a ring
// at the mouse end, in pixels (ScreenMode) over the scene; each demo draws its own circle.
// Differs from the book: yellow, 3 pixels wide, ends marked (not red: the demos' red marks an axis).
#pragma once
#include <vector>

#include "abinitio/Arcball.h"
#include "abinitio/Draw.h"

namespace abinitio::kit {

inline const vec3 arcballArcColor(1, .8f, 0);

// The arc of the arcball's current drag (nothing when it is not dragging), from its mouseDown and
// mouseMove; leaves the draw shader in ScreenMode.
inline void DrawArcballArc(const Arcball &arcball, int width, int height) {
    if (!arcball.Dragging()) return;
    UseDrawShader(ScreenMode(), width, height);
    std::vector<vec2> arc = arcball.DragArc(32);
    LineStrip(arc, arcballArcColor, 1, 3);
    Disk(arc.front(), 10, arcballArcColor);
    Disk(arc.back(), 10, arcballArcColor, 1, true);
}

}  // namespace abinitio::kit

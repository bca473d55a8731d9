// Widgets.h: the book's screen-space helpers (ch. 11): MouseOver, Mover, ScreenLine; without the
// abinitio:: prefix. The book's forms (no viewport size; GLFW cursor positions, y down) sit beside
// the framework's (framebuffer pixels, y up, viewport size given).
#pragma once
#include <type_traits>

#include "BookMouse.h"
#include "VecMat.h"
#include "abinitio/Widgets.h"

namespace abinitio::book {

// The book's MouseOver (sec. 11.5): is the cursor (x, y), as glfwGetCursorPos gives it, within
// proximity cursor units of p's projection under fullview in the current viewport? The cursor
// offsets are added to (x, y) first, to compensate for where the arrow's tip is (the book's bonus
// passes them as the 5th and 6th arguments). Chosen over the framework's form (x, y, p, fullview,
// w, h) when x and y are double, as GLFW gives them.
bool MouseOver(double x, double y, const vec3 &p, const mat4 &fullview, int xCursorOffset = 0,
               int yCursorOffset = 0, float proximity = 12);

}  // namespace abinitio::book

using abinitio::LinePlaneIntersect;
using abinitio::MouseOver;
using abinitio::ScreenD;
using abinitio::ScreenDSq;
using abinitio::ScreenLine;
using abinitio::ScreenRay;
using abinitio::book::MouseOver;

// The book's Mover (sec. 11.2, 11.5): abinitio::Mover plus the book's forms, which take GLFW cursor
// positions and read the viewport: mover.Down(&p, x, y, modelview, persp), mover.Drag(x, y,
// modelview, persp). The framework's forms (framebuffer pixels, y up, w, h) still work.
class Mover : public abinitio::Mover {
public:
    using abinitio::Mover::Down;
    using abinitio::Mover::Drag;
    // Grabs *p at the cursor (x, y) in the current viewport.
    void Down(vec3 *p, double x, double y, const mat4 &modelview, const mat4 &persp);
    // Grabs the origin (translation column) of *t.
    void Down(mat4 *t, double x, double y, const mat4 &modelview, const mat4 &persp);
    // The book's MouseButton passes its void *picked, set to &lightSource just before: a vec3.
    // Only a void * matches (a template for void alone), so no other pointer is taken for a vec3.
    template <typename T>
    requires std::is_void_v<T>
    void Down(T *p, double x, double y, const mat4 &modelview, const mat4 &persp) {
        Down(static_cast<vec3 *>(p), x, y, modelview, persp);
    }
    // Moves the grabbed point to follow the cursor; returns its displacement since Down ("the
    // change from mouse-down", sec. 22.2; the framework's form returns the last step's).
    vec3 Drag(double x, double y, const mat4 &modelview, const mat4 &persp);

private:
    vec3 pointAtDown;  // where the grabbed point was at the book form's Down
};

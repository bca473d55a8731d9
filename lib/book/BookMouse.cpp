// BookMouse.cpp: cursor (window coordinates, y down) to framebuffer pixels (y up), via GLFW.
#include "BookMouse.h"

#include <GLFW/glfw3.h>

#include <optional>

namespace abinitio::book {

namespace {

std::optional<WindowSizes> &Override() {
    static std::optional<WindowSizes> sizes;
    return sizes;
}

}  // namespace

// Tests give sizes here instead of opening a window at a content scale of 2.
void SetWindowSizesOverride(const WindowSizes *sizes) {
    if (sizes)
        Override() = *sizes;
    else
        Override().reset();
}

// glfwGetCurrentContext is null (and harmless) when GLFW is not initialised or no window is current.
WindowSizes CurrentWindowSizes() {
    if (Override()) return *Override();
    WindowSizes s;
    if (GLFWwindow *w = glfwGetCurrentContext()) {
        glfwGetWindowSize(w, &s.windowWidth, &s.windowHeight);
        glfwGetFramebufferSize(w, &s.framebufferWidth, &s.framebufferHeight);
    }
    if (s.windowWidth <= 0 || s.windowHeight <= 0 || s.framebufferWidth <= 0 || s.framebufferHeight <= 0) {
        int4 vp = CurrentViewport();
        s.windowWidth = s.framebufferWidth = vp.i1 + vp.i3;
        s.windowHeight = s.framebufferHeight = vp.i2 + vp.i4;
    }
    return s;
}

// One glGetIntegerv (a context must be current, as for the book's own forms); an empty viewport
// counts as 1 x 1, so no division by zero follows.
int4 CurrentViewport() {
    GLint vp[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, vp);
    return int4(vp[0], vp[1], vp[2] > 0 ? vp[2] : 1, vp[3] > 0 ? vp[3] : 1);
}

// Scales each axis by framebuffer/window and flips y about the framebuffer's height.
vec2 CursorToFramebuffer(double x, double y, const WindowSizes &s) {
    double sx = s.windowWidth > 0 ? double(s.framebufferWidth) / s.windowWidth : 1;
    double sy = s.windowHeight > 0 ? double(s.framebufferHeight) / s.windowHeight : 1;
    return vec2(float(x * sx), float(s.framebufferHeight - y * sy));
}

// Vertical framebuffer pixels per cursor unit.
float ContentScale(const WindowSizes &s) {
    return s.windowHeight > 0 ? float(s.framebufferHeight) / float(s.windowHeight) : 1.f;
}

// The framework's forms measure from the viewport's corner; the book's read the viewport itself.
vec2 CursorInViewport(double x, double y, int4 *viewport) {
    int4 vp = CurrentViewport();
    if (viewport) *viewport = vp;
    vec2 p = CursorToFramebuffer(x, y, CurrentWindowSizes());
    return vec2(p.x - float(vp.i1), p.y - float(vp.i2));
}

}  // namespace abinitio::book

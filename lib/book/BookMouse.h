// BookMouse.h: what the book's mouse calls need that the framework's do not. The book passes GLFW
// cursor positions (glfwGetCursorPos: window coordinates, origin at the upper left, y down) and lets
// the library read the viewport (sec. 6.6 "Ups and Downs"); the framework's forms take framebuffer
// pixels with y up and the viewport size. These map one to the other, correctly when the window's
// content scale is not 1 (a 500 x 500 window with a 1000 x 1000 framebuffer), where the book's own
// code mixes cursor and framebuffer units. Uses GLFW, so it lives here and not in lib/core.
#pragma once
#include "abinitio/GLXtras.h"
#include "abinitio/VecMat.h"

namespace abinitio::book {

// The current window's size in cursor units and its framebuffer's size in pixels.
struct WindowSizes {
    int windowWidth = 0, windowHeight = 0, framebufferWidth = 0, framebufferHeight = 0;
};

// Replaces the query of the current GLFW window (tests; an app without GLFW); nullptr restores it.
void SetWindowSizesOverride(const WindowSizes *sizes);
// The override, else the current GLFW context's window, else the viewport's extent for both
// (cursor units = pixels, as in a headless context).
WindowSizes CurrentWindowSizes();
// The current GL viewport: x, y, width, height in framebuffer pixels.
int4 CurrentViewport();
// A cursor position (window coordinates, y down) in framebuffer pixels with y up.
vec2 CursorToFramebuffer(double x, double y, const WindowSizes &sizes);
// Framebuffer pixels per cursor unit, vertically (2 on a typical high-DPI display).
float ContentScale(const WindowSizes &sizes);
// A cursor position relative to the lower-left corner of the current viewport, in framebuffer
// pixels with y up: what the framework's forms take with the viewport's width and height.
vec2 CursorInViewport(double x, double y, int4 *viewport);

}  // namespace abinitio::book

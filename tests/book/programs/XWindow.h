// XWindow.h: an X client for the window tests: finds a top-level window by its title, reads its
// pixels as they are on the screen, and asks it to close as a window manager's close box does.
// (Xlib's macros, None and Bool among them, stay in XWindow.cpp, away from gtest.)
#pragma once
#include <string>

#include "abinitio/Image.h"

namespace abinitio::test {

class XWindowClient {
public:
    // Connects to the X server on display (e.g. ":93"); false if it does not answer.
    bool Open(const std::string &display);
    ~XWindowClient();
    XWindowClient() = default;
    XWindowClient(const XWindowClient &) = delete;
    XWindowClient &operator=(const XWindowClient &) = delete;

    // The top-level window with this title, or 0 (no window manager runs: it is a child of the root).
    unsigned long Find(const std::string &title);
    // The window's pixels (rows bottom-up), or an empty image while it is not viewable.
    Image Capture(unsigned long window);
    // Sends WM_DELETE_WINDOW, which GLFW turns into glfwWindowShouldClose.
    void Close(unsigned long window);

private:
    void *display = nullptr;
};

}  // namespace abinitio::test

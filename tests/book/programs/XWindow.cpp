// XWindow.cpp: the Xlib side of the window tests (see XWindow.h).
#include "XWindow.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace abinitio::test {
namespace {

// Xlib's default error handler exits; a window may go between finding and reading it, which the
// caller sees as an empty capture instead.
int IgnoreXError(Display *, XErrorEvent *) { return 0; }

// A colour channel of an X pixel, given the visual's mask for it, as 0..255.
int Channel(unsigned long pixel, unsigned long mask) {
    if (!mask) return 0;
    int shift = 0;
    while (!((mask >> shift) & 1)) shift++;
    return int(((pixel & mask) >> shift) * 255 / (mask >> shift));
}

}  // namespace

bool XWindowClient::Open(const std::string &name) {
    XSetErrorHandler(IgnoreXError);
    if (!display) display = XOpenDisplay(name.c_str());
    return display != nullptr;
}

XWindowClient::~XWindowClient() {
    if (display) XCloseDisplay(static_cast<Display *>(display));
}

unsigned long XWindowClient::Find(const std::string &title) {
    Display *d = static_cast<Display *>(display);
    if (!d) return 0;
    Window root = DefaultRootWindow(d), parent, *children = nullptr, found = 0;
    unsigned count = 0;
    if (!XQueryTree(d, root, &root, &parent, &children, &count)) return 0;
    for (unsigned i = 0; i < count && !found; i++) {
        char *name = nullptr;
        if (XFetchName(d, children[i], &name) && name) {
            if (title == name) found = children[i];
            XFree(name);
        }
    }
    if (children) XFree(children);
    return found;
}

Image XWindowClient::Capture(unsigned long window) {
    Display *d = static_cast<Display *>(display);
    XWindowAttributes attributes;
    if (!d || !XGetWindowAttributes(d, window, &attributes) || attributes.map_state != IsViewable) return {};
    XImage *shot = XGetImage(d, window, 0, 0, attributes.width, attributes.height, AllPlanes, ZPixmap);
    if (!shot) return {};
    Image image(attributes.width, attributes.height);
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++) {
            unsigned long pixel = XGetPixel(shot, x, y);
            uint8_t *p = image.At(x, image.height - 1 - y);  // X rows go down, Image rows up
            p[0] = uint8_t(Channel(pixel, shot->red_mask));
            p[1] = uint8_t(Channel(pixel, shot->green_mask));
            p[2] = uint8_t(Channel(pixel, shot->blue_mask));
            p[3] = 255;
        }
    XDestroyImage(shot);
    return image;
}

void XWindowClient::Close(unsigned long window) {
    Display *d = static_cast<Display *>(display);
    if (!d || !window) return;
    XEvent event = {};
    event.xclient.type = ClientMessage;
    event.xclient.window = window;
    event.xclient.message_type = XInternAtom(d, "WM_PROTOCOLS", False);
    event.xclient.format = 32;
    event.xclient.data.l[0] = long(XInternAtom(d, "WM_DELETE_WINDOW", False));
    event.xclient.data.l[1] = CurrentTime;
    XSendEvent(d, window, False, NoEventMask, &event);
    XFlush(d);
}

}  // namespace abinitio::test

// Magnifier.h: sec. 11.4's pixel zoom — a small window of the framebuffer shown enlarged, each
// pixel as a blockSize x blockSize square, to inspect individual pixels (ch. 13 compares
// anti-aliasing with it). Its source window can be dragged with the mouse.
//
//   Magnifier mag(xSource, ySource, xDispSize, yDispSize, pSize);  // as in the book
//   mag.Display(int2(10, 10), width, height);                      // at the end of Display
//   mag.Display(int2(10, 10));                                     // the book's: reads the viewport
#pragma once
#include "abinitio/Draw.h"
#include "abinitio/RenderTarget.h"

namespace abinitio {

class Magnifier {
public:
    // Source window centred on srcLoc (pixels, origin lower left); display of displaySize pixels;
    // blockSize pixels per magnified pixel. The window holds displaySize/blockSize source pixels.
    explicit Magnifier(int2 srcLoc = int2(100, 100), int2 displaySize = int2(200, 200), int blockSize = 20);
    // The book's form: Magnifier mag(xSource, ySource, xDispSize, yDispSize, pSize).
    Magnifier(int xSource, int ySource, int xDispSize, int yDispSize, int blockSize);
    Magnifier(const Magnifier &) = delete;
    Magnifier &operator=(const Magnifier &) = delete;

    // Copies the source window from the bound read framebuffer (multisampled ones are resolved)
    // and draws it enlarged, lower-left corner at displayLoc, into the bound draw framebuffer, a
    // width x height viewport (the framebuffer's size, which also bounds the source window). Pixels
    // of the window outside the framebuffer show dark grey. Draws on top (no depth test); restores
    // the caller's bindings. showSrcWindow outlines the source window too.
    void Display(int2 displayLoc, int width, int height, bool showSrcWindow = true);
    // The book's form, Magnifier::Display(loc) (sec. 11.4): the size is the current viewport's extent
    // (GL_VIEWPORT, from the framebuffer's lower left), as the book's library reads it.
    void Display(int2 displayLoc, bool showSrcWindow = true);

    // How many source pixels across and up the window holds.
    int2 SourceSize() const;
    // Lower-left pixel of the source window.
    int2 SourceCorner() const;
    // True when (x, y) is inside the source window.
    bool Hit(float x, float y) const;
    // Starts moving the source window with the mouse (keeps the grab offset).
    void Down(float x, float y);
    // Moves the source window to follow the mouse.
    void Drag(float x, float y);
    // Deletes the GL objects (call with the context current).
    void Release();

    int2 srcLoc, displaySize;
    int blockSize = 20;
    vec3 frameColor = vec3(1, 1, 1), srcColor = vec3(1, 1, 0);

private:
    bool Ready(int2 size);
    Program program;
    VertexArray vao;
    RenderTarget window;  // the source window's pixels, copied by a blit
    Drawer draw;          // its own, so the caller's Draw view and viewport stay untouched
    vec2 grab;            // srcLoc minus the mouse at Down
};

}  // namespace abinitio

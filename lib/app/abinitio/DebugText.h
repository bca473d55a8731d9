// DebugText.h: plain screen text with no font file (stb_easy_font's line-segment glyphs), for
// help overlays and the info demo. Chapter 17's Text module is the real, FreeType-based one.
#pragma once
#include <string>

#include "abinitio/GLObjects.h"
#include "abinitio/VecMat.h"

namespace abinitio {

class DebugText {
public:
    // Draws text (newlines allowed) with its top-left corner at pixel (x, y) measured from the
    // lower left of a width x height viewport; scale 2 gives glyphs about 14 pixels tall.
    void Draw(const std::string &text, float x, float y, int width, int height, float scale = 2,
              vec3 color = vec3(1, 1, 1));
    // Height of one line in pixels at scale.
    static float LineHeight(float scale = 2) { return 12 * scale; }
    // The app's overlay over the whole default framebuffer: help (when not empty) from the top in
    // yellow and status (when not empty) at the bottom in red, each with a dark shadow so that it
    // reads on any background; the text is larger on larger windows.
    void DrawOverlay(const std::string &help, const std::string &status, int width, int height);

private:
    bool Build();
    Program program;
    VertexArray vao;
    Buffer vbo, ebo;
};

}  // namespace abinitio

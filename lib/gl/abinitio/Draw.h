// Draw.h: the book's immediate-style drawing (sec. 11.3, 11.5, ch. 16): lines, disks, quads,
// triangles and arrows in 3-D (under camera.fullview) or 2-D (under ScreenMode(), in pixels), with
// their own small shaders, so an application can mark a light or a control point without writing any.
//
//   UseDrawShader(camera.fullview, width, height);  // or SetDrawViewport(w, h) once per resize
//   Disk(lightSource, 12, vec3(1, 0, 0));
//   UseDrawShader(ScreenMode());
//   Line(vec2(10, 10), vec2(100, 40), 3, vec3(1, 1, 0));
//
// Core profile throughout, so none of the original's glPointSize / glLineWidth limits:
// - Lines of any width are screen-aligned quads made in a geometry shader, with round caps (and so
//   round joins in a LineStrip) and a 1-pixel anti-aliased edge; the width is in pixels.
// - Disks of any diameter are quads made from one point, with a smoothstep-like anti-aliased edge.
// - Solid quads are two triangles (no GL_QUADS).
// Widths and diameters are measured in the viewport size given to UseDrawShader or SetDrawViewport;
// only if none was ever given is GL_VIEWPORT read (at UseDrawShader and ScreenMode, not per primitive).
// Each primitive draws with blending (alpha = opacity times edge coverage, the "over" operator) and
// honours the depth test as the caller left it (disable GL_DEPTH_TEST to draw on top). It restores
// the caller's program, vertex array, array buffer and blend state afterwards.
// Where lines overlap (LineStrip joins, arrow heads) translucent lines blend twice.
#pragma once
#include <vector>

#include "abinitio/Camera.h"  // ScreenMode(w, h), ScreenPoint
#include "abinitio/GLObjects.h"
#include "abinitio/Widgets.h"  // ScreenLine, ScreenDSq, MouseOver

namespace abinitio {

struct DrawCorner;  // Draw.cpp: a segment's or dot's corner where there are no geometry shaders (ES)

// One context's drawing programs, buffers and state. The free functions below use the current
// context's Drawer (CurrentDrawer()); an application may also own one. GL objects are made on first
// use, with that context current, and deleted by Release() or the destructor.
class Drawer {
public:
    Drawer() = default;
    Drawer(const Drawer &) = delete;
    Drawer &operator=(const Drawer &) = delete;

    // The transform from the primitives' coordinates to clip space (camera.fullview, or ScreenMode()).
    void SetView(const mat4 &view) { this->view = view; }
    const mat4 &View() const { return view; }
    // The viewport size in pixels that widths and diameters are measured in.
    void SetViewport(int width, int height);
    // For code that never calls SetViewport: takes GL_VIEWPORT's size (once, not per primitive).
    void TakeGLViewportIfUnset();
    // The size set with SetViewport (or taken from GL_VIEWPORT); 1 x 1 if neither happened.
    int2 Viewport() const { return viewport; }

    // A line from p1 (colour c1) to p2 (colour c2), width pixels wide.
    void Line(vec3 p1, vec3 p2, float width, vec3 c1, vec3 c2, float opacity = 1);
    // Connected lines through n points; closed adds the segment from the last point to the first.
    void LineStrip(const vec3 *points, int n, vec3 color, float opacity, float width, bool closed = false);
    // A round dot diameter pixels across, or a ring of that outer diameter.
    void Disk(vec3 p, float diameter, vec3 color, float opacity = 1, bool ring = false);
    // n/3 triangles with per-vertex colours.
    void Triangles(const vec3 *points, const vec3 *colors, int n, float opacity = 1);

    // Deletes the GL objects (call with this Drawer's context current).
    void Release();

private:
    struct Vertex {
        vec3 point, color;
    };
    bool Ready();
    void Upload(const Vertex *vertices, int n);
    // ES (no geometry shaders): segments and dots as the corners of their rectangles.
    void UploadCorners(const std::vector<DrawCorner> &corners);
    // Binds program p with the view (and viewport) uniforms set.
    void Begin(GLuint p);
    mat4 view;
    int2 viewport = int2(1, 1);
    bool viewportSet = false, failed = false, expanded = false;
    Program triangles, lines, disks;
    VertexArray vao;
    Buffer vbo;
};

// The Drawer of the current context, created on first use (one per context).
Drawer &CurrentDrawer();
// Deletes the current context's Drawer; call before destroying a context that used Draw.
void ReleaseDrawResources();

// Sets the viewport size (pixels) that Draw measures widths and diameters in; call on every resize.
void SetDrawViewport(int width, int height);
// Selects the view for the following primitives: camera.fullview for 3-D, ScreenMode() for pixels.
void UseDrawShader(const mat4 &view);
// As above, setting the viewport size too.
void UseDrawShader(const mat4 &view, int width, int height);
// The view set by UseDrawShader.
mat4 GetDrawView();
// Pixels (origin lower left) of the Draw viewport to NDC; see ScreenMode(w, h) in Camera.h.
mat4 ScreenMode();

// Lines (width in pixels; round caps). The 2-D forms put z = 0.
void Line(vec3 p1, vec3 p2, float width, vec3 color, float opacity = 1);
void Line(vec3 p1, vec3 p2, float width, vec3 color1, vec3 color2, float opacity = 1);
void Line(vec2 p1, vec2 p2, float width, vec3 color, float opacity = 1);
void Line(vec2 p1, vec2 p2, float width, vec3 color1, vec3 color2, float opacity = 1);
void Line(int x1, int y1, int x2, int y2, float width, vec3 color, float opacity = 1);
// Connected lines through the points.
void LineStrip(const std::vector<vec3> &points, vec3 color, float opacity = 1, float width = 1);
void LineStrip(int n, const vec3 *points, vec3 color, float opacity = 1, float width = 1);
void LineStrip(const std::vector<vec2> &points, vec3 color, float opacity = 1, float width = 1);

// A round, anti-aliased dot diameter pixels across (any size); ring draws only its outline,
// max(2, diameter/8) pixels thick.
void Disk(vec3 p, float diameter, vec3 color, float opacity = 1, bool ring = false);
void Disk(vec2 p, float diameter, vec3 color, float opacity = 1, bool ring = false);

// A quadrilateral p1-p2-p3-p4 (in order around it): filled (two triangles) or outlined.
void Quad(vec3 p1, vec3 p2, vec3 p3, vec3 p4, bool solid, vec3 color, float opacity = 1, float lineWidth = 1);
void Quad(vec2 p1, vec2 p2, vec2 p3, vec2 p4, bool solid, vec3 color, float opacity = 1, float lineWidth = 1);
// An axis-aligned rectangle between corners (x1, y1) and (x2, y2).
void Quad(float x1, float y1, float x2, float y2, bool solid, vec3 color, float opacity = 1,
          float lineWidth = 1);

// A filled triangle with colours interpolated from its corners.
void Triangle(vec3 p1, vec3 p2, vec3 p3, vec3 c1, vec3 c2, vec3 c3, float opacity = 1);
void Triangle(vec3 p1, vec3 p2, vec3 p3, vec3 color, float opacity = 1);

// A 2-D arrow from base to head drawn as three lines (sec. 11.3): the head is headSize long and
// headSize wide, in the current view's units (pixels under ScreenMode()).
void Arrow(vec2 base, vec2 head, vec3 color, float lineWidth = 1, float headSize = 8);
// A 3-D arrow from base to base+v: its lines are 3-D (so depth-tested) but its head looks 2-D,
// headSize pixels long at the projected tip. Draws under persp*modelview and restores the view.
void ArrowV(vec3 base, vec3 v, const mat4 &modelview, const mat4 &persp, vec3 color, float lineWidth = 1,
            float headSize = 8);

}  // namespace abinitio

#include "abinitio/Draw.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "abinitio/ContextResources.h"

namespace abinitio {

// One corner of an expanded segment or dot (ES only; see expandedLineVertexShader).
struct DrawCorner {
    vec3 a, ca, b, cb;
    float corner;
};

namespace {

// Shared by all three programs: fixed attribute locations, so one vertex array serves them all.
const char *vertexShader = R"(
    #version 410 core
    layout(location = 0) in vec3 point;
    layout(location = 1) in vec3 color;
    uniform mat4 view;
    out vec3 vColor;
    void main() {
        gl_Position = view * vec4(point, 1);
        vColor = color;
    }
)";

const char *trianglePixelShader = R"(
    #version 410 core
    in vec3 vColor;
    uniform float opacity;
    out vec4 pColor;
    void main() { pColor = vec4(vColor, opacity); }
)";

// Each segment becomes a screen-aligned rectangle reaching 1 pixel past the line's round-capped
// outline; the pixel shader measures each fragment's distance to the segment in pixels.
const char *lineGeometryShader = R"(
    #version 410 core
    layout(lines) in;
    layout(triangle_strip, max_vertices = 4) out;
    in vec3 vColor[];
    uniform vec2 viewport;
    uniform float halfWidth;
    flat out vec2 end1, end2;
    flat out vec3 color1, color2;
    noperspective out vec2 pixel;
    vec2 Pixel(vec4 c) { return (c.xy / c.w * .5 + .5) * viewport; }
    vec4 Clip(vec2 px, vec4 c) { return vec4((px / viewport * 2 - 1) * c.w, c.z, c.w); }
    void main() {
        vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
        vec3 ca = vColor[0], cb = vColor[1];
        // Clip to the near plane (z > -w) so the divide by w never meets w <= 0.
        float da = a.z + a.w, db = b.z + b.w;
        if (da < 0 && db < 0) return;
        if (da < 0) { float t = da / (da - db); a = mix(a, b, t); ca = mix(ca, cb, t); }
        if (db < 0) { float t = db / (db - da); b = mix(b, a, t); cb = mix(cb, ca, t); }
        vec2 pa = Pixel(a), pb = Pixel(b), d = pb - pa;
        float len = length(d), r = halfWidth + 1;
        vec2 u = len > 1e-4 ? d / len : vec2(1, 0), n = vec2(-u.y, u.x);
        vec2 corners[4] = vec2[4](pa - r * (u - n), pa - r * (u + n), pb + r * (u + n), pb + r * (u - n));
        for (int i = 0; i < 4; i++) {
            end1 = pa; end2 = pb; color1 = ca; color2 = cb;
            pixel = corners[i];
            gl_Position = Clip(corners[i], i < 2 ? a : b);
            EmitVertex();
        }
        EndPrimitive();
    }
)";

// Coverage falls from 1 to 0 over the pixel straddling the outline, so the summed coverage across
// the line is its width. The body of both line pixel shaders: each says where its pixel comes from.
const char *linePixelBody = R"(
    flat in vec2 end1, end2;
    flat in vec3 color1, color2;
    uniform float halfWidth, opacity;
    out vec4 pColor;
    void Shade(vec2 px) {
        vec2 d = end2 - end1;
        float len2 = dot(d, d);
        float t = len2 > 0 ? clamp(dot(px - end1, d) / len2, 0, 1) : 0;
        float coverage = clamp(halfWidth + .5 - length(px - end1 - t * d), 0, 1);
        if (coverage <= 0) discard;
        pColor = vec4(mix(color1, color2, t), coverage * opacity);
    }
)";

// One point becomes a square one pixel larger than the disk all round.
const char *diskGeometryShader = R"(
    #version 410 core
    layout(points) in;
    layout(triangle_strip, max_vertices = 4) out;
    in vec3 vColor[];
    uniform vec2 viewport;
    uniform float radius;
    noperspective out vec2 offset;
    flat out vec3 color;
    void main() {
        vec4 p = gl_in[0].gl_Position;
        if (p.w <= 0) return;  // at or behind the eye
        float r = radius + 1;
        for (int i = 0; i < 4; i++) {
            offset = r * vec2(i % 2 == 0 ? -1 : 1, i < 2 ? -1 : 1);
            color = vColor[0];
            gl_Position = p + vec4(2 * offset / viewport * p.w, 0, 0);
            EmitVertex();
        }
        EndPrimitive();
    }
)";

// ringHalfWidth 0 is a solid disk; otherwise only a band of that half-width inside the rim. The body
// of both disk pixel shaders: each says where its offset from the centre comes from.
const char *diskPixelBody = R"(
    flat in vec3 color;
    uniform float radius, ringHalfWidth, opacity;
    out vec4 pColor;
    void Shade(vec2 px) {
        float d = length(px);
        float coverage = ringHalfWidth > 0 ? clamp(ringHalfWidth + .5 - abs(d - (radius - ringHalfWidth)), 0, 1)
                                           : clamp(radius + .5 - d, 0, 1);
        if (coverage <= 0) discard;
        pColor = vec4(color, coverage * opacity);
    }
)";

// OpenGL ES 3.0 (WebGL2) has no geometry shaders: there each segment and dot arrives as the corners
// of its rectangle, each vertex with both ends (or the centre) and its corner number, and the vertex
// shader places the corner as the geometry shaders above do. The screen-linear (noperspective)
// pixel position is interpolated as (pixel * w, w) and divided back in the pixel shader.
const char *expandedLineVertexShader = R"(
    #version 410 core
    layout(location = 0) in vec3 pointA;
    layout(location = 1) in vec3 colorA;
    layout(location = 2) in vec3 pointB;
    layout(location = 3) in vec3 colorB;
    layout(location = 4) in float corner;
    uniform mat4 view;
    uniform vec2 viewport;
    uniform float halfWidth;
    flat out vec2 end1, end2;
    flat out vec3 color1, color2;
    out vec3 pixelW;
    vec2 Pixel(vec4 c) { return (c.xy / c.w * .5 + .5) * viewport; }
    vec4 Clip(vec2 px, vec4 c) { return vec4((px / viewport * 2 - 1) * c.w, c.z, c.w); }
    void main() {
        vec4 a = view * vec4(pointA, 1), b = view * vec4(pointB, 1);
        vec3 ca = colorA, cb = colorB;
        float da = a.z + a.w, db = b.z + b.w;
        if (da < 0 && db < 0) { gl_Position = vec4(0, 0, 2, 1); return; }
        if (da < 0) { float t = da / (da - db); a = mix(a, b, t); ca = mix(ca, cb, t); }
        if (db < 0) { float t = db / (db - da); b = mix(b, a, t); cb = mix(cb, ca, t); }
        vec2 pa = Pixel(a), pb = Pixel(b), d = pb - pa;
        float len = length(d), r = halfWidth + 1;
        vec2 u = len > 1e-4 ? d / len : vec2(1, 0), n = vec2(-u.y, u.x);
        int i = int(corner);
        vec2 c = i == 0 ? pa - r * (u - n) : i == 1 ? pa - r * (u + n) : i == 2 ? pb + r * (u + n) : pb + r * (u - n);
        end1 = pa; end2 = pb; color1 = ca; color2 = cb;
        gl_Position = Clip(c, i < 2 ? a : b);
        pixelW = vec3(c * gl_Position.w, gl_Position.w);
    }
)";

const char *expandedDiskVertexShader = R"(
    #version 410 core
    layout(location = 0) in vec3 pointA;
    layout(location = 1) in vec3 colorA;
    layout(location = 4) in float corner;
    uniform mat4 view;
    uniform vec2 viewport;
    uniform float radius;
    flat out vec3 color;
    out vec3 offsetW;
    void main() {
        vec4 p = view * vec4(pointA, 1);
        if (p.w <= 0) { gl_Position = vec4(0, 0, 2, 1); return; }
        int i = int(corner);
        vec2 offset = (radius + 1) * vec2(i % 2 == 0 ? -1 : 1, i < 2 ? -1 : 1);
        color = colorA;
        gl_Position = p + vec4(2 * offset / viewport * p.w, 0, 0);
        offsetW = vec3(offset * gl_Position.w, gl_Position.w);
    }
)";

// The pixel shaders of lines and disks: a body and where its pixel (or offset from the centre) comes
// from, a geometry shader's noperspective varying or, expanded (ES), one divided back from (v * w, w).
std::string PixelShader(const char *body, const char *name, bool expanded) {
    std::string n = name, w = n + "W";
    std::string in = expanded ? "in vec3 " + w + ";\n" : "noperspective in vec2 " + n + ";\n";
    std::string at = expanded ? w + ".xy / " + w + ".z" : n;
    return "#version 410 core\n" + in + body + "void main() { Shade(" + at + "); }\n";
}

// The corners of the segments (p[i], p[i+1]) as two triangles each, in the strip order the
// geometry shader emits (0 1 2, 2 1 3).
std::vector<DrawCorner> SegmentCorners(const std::vector<std::pair<vec3, vec3>> &points,
                                       const std::vector<std::pair<vec3, vec3>> &colors) {
    std::vector<DrawCorner> out;
    for (size_t s = 0; s < points.size(); s++)
        for (int k : {0, 1, 2, 2, 1, 3})
            out.push_back({points[s].first, colors[s].first, points[s].second, colors[s].second, float(k)});
    return out;
}

// Sets the vertex array's attributes for DrawCorner (ES) or for the plain vertex {point, color}.
void CornerAttributes(bool corners, GLsizei plainStride) {
    if (corners) {
        for (GLuint i = 0; i < 5; i++) glEnableVertexAttribArray(i);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(DrawCorner), (void *)offsetof(DrawCorner, a));
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(DrawCorner), (void *)offsetof(DrawCorner, ca));
        glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(DrawCorner), (void *)offsetof(DrawCorner, b));
        glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, sizeof(DrawCorner), (void *)offsetof(DrawCorner, cb));
        glVertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, sizeof(DrawCorner),
                              (void *)offsetof(DrawCorner, corner));
    } else {
        for (GLuint i = 2; i < 5; i++) glDisableVertexAttribArray(i);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, plainStride, (void *)0);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, plainStride, (void *)sizeof(vec3));
    }
}

// Saves the bindings Draw changes and puts them back, so a demo that bound its own program or
// vertex array once is not disturbed; sets "over" blending for the draw.
class StateGuard {
public:
    StateGuard() {
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &buffer);
        blend = glIsEnabled(GL_BLEND);
        glGetIntegerv(GL_BLEND_SRC_RGB, &func[0]);
        glGetIntegerv(GL_BLEND_DST_RGB, &func[1]);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &func[2]);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &func[3]);
        glEnable(GL_BLEND);
        // Destination alpha accumulates coverage too, so offscreen pictures read back sensibly.
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    ~StateGuard() {
        glBlendFuncSeparate(GLenum(func[0]), GLenum(func[1]), GLenum(func[2]), GLenum(func[3]));
        if (!blend) glDisable(GL_BLEND);
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(buffer));
        glBindVertexArray(GLuint(vao));
        // A program deleted while current stays current only until replaced: then it is gone.
        glUseProgram(program && glIsProgram(GLuint(program)) ? GLuint(program) : 0);
    }

private:
    GLint program = 0, vao = 0, buffer = 0, func[4] = {};
    GLboolean blend = GL_FALSE;
};

}  // namespace

// ---------------------------------------------------------------- Drawer

// Sizes below 1 become 1, so the shaders never divide by zero.
void Drawer::SetViewport(int width, int height) {
    viewport = int2(width > 0 ? width : 1, height > 0 ? height : 1);
    viewportSet = true;
}

// The book's UseDrawShader(view) gives no size: fall back on the GL's, read here and not per primitive.
void Drawer::TakeGLViewportIfUnset() {
    if (viewportSet) return;
    GLint vp[4] = {0, 0, 1, 1};
    glGetIntegerv(GL_VIEWPORT, vp);
    viewport = int2(vp[2] > 0 ? vp[2] : 1, vp[3] > 0 ? vp[3] : 1);
}

// Builds the programs and the vertex array on first use; a failure is reported once.
bool Drawer::Ready() {
    if (vao) return true;
    if (failed) return false;
    triangles.Reset(LinkProgramViaCode(&vertexShader, &trianglePixelShader));
    expanded = ContextIsES();
    std::string linePixel = PixelShader(linePixelBody, "pixel", expanded),
                diskPixel = PixelShader(diskPixelBody, "offset", expanded);
    const char *linePixelShader = linePixel.c_str(), *diskPixelShader = diskPixel.c_str();
    if (expanded) {  // no geometry shaders: the corners come from the CPU (see expandedLineVertexShader)
        lines.Reset(LinkProgramViaCode(&expandedLineVertexShader, &linePixelShader));
        disks.Reset(LinkProgramViaCode(&expandedDiskVertexShader, &diskPixelShader));
    } else {
        lines.Reset(
            LinkProgramViaCode(&vertexShader, nullptr, nullptr, &lineGeometryShader, &linePixelShader));
        disks.Reset(
            LinkProgramViaCode(&vertexShader, nullptr, nullptr, &diskGeometryShader, &diskPixelShader));
    }
    if (!triangles || !lines || !disks) {
        std::fprintf(stderr, "Draw: cannot build the draw shaders; nothing will be drawn\n");
        failed = true;
        return false;
    }
    GLint oldVao = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &oldVao);
    vao.Create();
    vbo.Create(GL_ARRAY_BUFFER, nullptr, 0, GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void *)offsetof(Vertex, point));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void *)offsetof(Vertex, color));
    glBindVertexArray(GLuint(oldVao));
    return true;
}

// Replaces the vertex buffer's contents (orphaning the old storage, so no wait on the GPU).
void Drawer::Upload(const Vertex *vertices, int n) {
    vao.Bind();
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    if (expanded) CornerAttributes(false, sizeof(Vertex));
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * sizeof(Vertex)), vertices, GL_STREAM_DRAW);
}

// ES only: uploads the corners of segments or dots and draws their triangles with the bound program.
void Drawer::UploadCorners(const std::vector<DrawCorner> &corners) {
    vao.Bind();
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    CornerAttributes(true, 0);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(DrawCorner)), corners.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(corners.size()));
}

// Binds program p and gives it the view (and, for the expanding shaders, the viewport).
void Drawer::Begin(GLuint p) {
    glUseProgram(p);
    SetUniform(p, "view", view);
    if (p != triangles) {
        int2 size = Viewport();
        SetUniform(p, "viewport", vec2(float(size.i1), float(size.i2)));
    }
}

// Two vertices through the line geometry shader.
void Drawer::Line(vec3 p1, vec3 p2, float width, vec3 c1, vec3 c2, float opacity) {
    if (width <= 0) return;
    StateGuard guard;  // first, so building the objects on first use disturbs nothing
    if (!Ready()) return;
    Begin(lines);
    SetUniform(lines, "halfWidth", width / 2);
    SetUniform(lines, "opacity", opacity);
    if (expanded) {
        UploadCorners(SegmentCorners({{p1, p2}}, {{c1, c2}}));
        return;
    }
    Vertex v[2] = {{p1, c1}, {p2, c2}};
    Upload(v, 2);
    glDrawArrays(GL_LINES, 0, 2);
}

// GL_LINE_STRIP / GL_LINE_LOOP feed the same per-segment geometry shader as Line.
void Drawer::LineStrip(const vec3 *points, int n, vec3 color, float opacity, float width, bool closed) {
    if (n < 2 || width <= 0) return;
    StateGuard guard;
    if (!Ready()) return;
    Begin(lines);
    SetUniform(lines, "halfWidth", width / 2);
    SetUniform(lines, "opacity", opacity);
    if (expanded) {
        std::vector<std::pair<vec3, vec3>> segments, colors;
        for (int i = 0; i + 1 < n + (closed ? 1 : 0); i++)
            segments.push_back({points[i], points[(i + 1) % n]}), colors.push_back({color, color});
        UploadCorners(SegmentCorners(segments, colors));
        return;
    }
    std::vector<Vertex> v(static_cast<size_t>(n));
    for (int i = 0; i < n; i++) v[size_t(i)] = {points[i], color};
    Upload(v.data(), n);
    glDrawArrays(closed ? GL_LINE_LOOP : GL_LINE_STRIP, 0, n);
}

// One point through the disk geometry shader.
void Drawer::Disk(vec3 p, float diameter, vec3 color, float opacity, bool ring) {
    if (diameter <= 0) return;
    StateGuard guard;
    if (!Ready()) return;
    Begin(disks);
    SetUniform(disks, "radius", diameter / 2);
    SetUniform(disks, "ringHalfWidth", ring ? std::max(2.f, diameter / 8) / 2 : 0.f);
    SetUniform(disks, "opacity", opacity);
    if (expanded) {
        UploadCorners(SegmentCorners({{p, p}}, {{color, color}}));
        return;
    }
    Vertex v = {p, color};
    Upload(&v, 1);
    glDrawArrays(GL_POINTS, 0, 1);
}

// Plain triangles: no geometry shader, no edge anti-aliasing beyond multisampling.
void Drawer::Triangles(const vec3 *points, const vec3 *colors, int n, float opacity) {
    if (n < 3) return;
    StateGuard guard;
    if (!Ready()) return;
    std::vector<Vertex> v(static_cast<size_t>(n));
    for (int i = 0; i < n; i++) v[size_t(i)] = {points[i], colors[i]};
    Upload(v.data(), n);
    Begin(triangles);
    SetUniform(triangles, "opacity", opacity);
    glDrawArrays(GL_TRIANGLES, 0, n - n % 3);
}

// Deletes the GL objects; the next primitive builds them again.
void Drawer::Release() {
    triangles.Reset();
    lines.Reset();
    disks.Reset();
    vao.Reset();
    vbo.Reset();
    failed = false;
}

// ---------------------------------------------------------------- the current context's Drawer

Drawer &CurrentDrawer() { return CurrentResources().Get<Drawer>(); }

// Deletes the current context's objects and forgets its Drawer.
void ReleaseDrawResources() { CurrentDrawer().Release(); }

// The free functions below forward to the current context's Drawer.
void SetDrawViewport(int width, int height) { CurrentDrawer().SetViewport(width, height); }

void UseDrawShader(const mat4 &view) {
    Drawer &d = CurrentDrawer();
    d.TakeGLViewportIfUnset();
    d.SetView(view);
}

void UseDrawShader(const mat4 &view, int width, int height) {
    Drawer &d = CurrentDrawer();
    d.SetViewport(width, height);
    d.SetView(view);
}

mat4 GetDrawView() { return CurrentDrawer().View(); }

// ScreenMode(w, h) of the Draw viewport.
mat4 ScreenMode() {
    Drawer &d = CurrentDrawer();
    d.TakeGLViewportIfUnset();
    return ScreenMode(d.Viewport().i1, d.Viewport().i2);
}

// ---------------------------------------------------------------- primitives

void Line(vec3 p1, vec3 p2, float width, vec3 color, float opacity) {
    CurrentDrawer().Line(p1, p2, width, color, color, opacity);
}

void Line(vec3 p1, vec3 p2, float width, vec3 color1, vec3 color2, float opacity) {
    CurrentDrawer().Line(p1, p2, width, color1, color2, opacity);
}

void Line(vec2 p1, vec2 p2, float width, vec3 color, float opacity) {
    CurrentDrawer().Line(vec3(p1), vec3(p2), width, color, color, opacity);
}

void Line(vec2 p1, vec2 p2, float width, vec3 color1, vec3 color2, float opacity) {
    CurrentDrawer().Line(vec3(p1), vec3(p2), width, color1, color2, opacity);
}

void Line(int x1, int y1, int x2, int y2, float width, vec3 color, float opacity) {
    Line(vec2(float(x1), float(y1)), vec2(float(x2), float(y2)), width, color, opacity);
}

void LineStrip(const std::vector<vec3> &points, vec3 color, float opacity, float width) {
    CurrentDrawer().LineStrip(points.data(), int(points.size()), color, opacity, width);
}

void LineStrip(int n, const vec3 *points, vec3 color, float opacity, float width) {
    CurrentDrawer().LineStrip(points, n, color, opacity, width);
}

void LineStrip(const std::vector<vec2> &points, vec3 color, float opacity, float width) {
    std::vector<vec3> p(points.begin(), points.end());
    CurrentDrawer().LineStrip(p.data(), int(p.size()), color, opacity, width);
}

void Disk(vec3 p, float diameter, vec3 color, float opacity, bool ring) {
    CurrentDrawer().Disk(p, diameter, color, opacity, ring);
}

void Disk(vec2 p, float diameter, vec3 color, float opacity, bool ring) {
    CurrentDrawer().Disk(vec3(p), diameter, color, opacity, ring);
}

// Two triangles sharing the p1-p3 diagonal, or a closed strip of lines.
void Quad(vec3 p1, vec3 p2, vec3 p3, vec3 p4, bool solid, vec3 color, float opacity, float lineWidth) {
    if (solid) {
        vec3 points[6] = {p1, p2, p3, p1, p3, p4}, colors[6] = {color, color, color, color, color, color};
        CurrentDrawer().Triangles(points, colors, 6, opacity);
    } else {
        vec3 points[4] = {p1, p2, p3, p4};
        CurrentDrawer().LineStrip(points, 4, color, opacity, lineWidth, true);
    }
}

void Quad(vec2 p1, vec2 p2, vec2 p3, vec2 p4, bool solid, vec3 color, float opacity, float lineWidth) {
    Quad(vec3(p1), vec3(p2), vec3(p3), vec3(p4), solid, color, opacity, lineWidth);
}

void Quad(float x1, float y1, float x2, float y2, bool solid, vec3 color, float opacity, float lineWidth) {
    Quad(vec2(x1, y1), vec2(x2, y1), vec2(x2, y2), vec2(x1, y2), solid, color, opacity, lineWidth);
}

void Triangle(vec3 p1, vec3 p2, vec3 p3, vec3 c1, vec3 c2, vec3 c3, float opacity) {
    vec3 points[3] = {p1, p2, p3}, colors[3] = {c1, c2, c3};
    CurrentDrawer().Triangles(points, colors, 3, opacity);
}

void Triangle(vec3 p1, vec3 p2, vec3 p3, vec3 color, float opacity) {
    Triangle(p1, p2, p3, color, color, color, opacity);
}

// The head's two barbs end headSize back along the shaft and headSize/2 to either side.
void Arrow(vec2 base, vec2 head, vec3 color, float lineWidth, float headSize) {
    Line(base, head, lineWidth, color);
    vec2 d = head - base;
    if (headSize <= 0 || length(d) == 0) return;
    vec2 back = normalize(d) * headSize, side(-back.y / 2, back.x / 2);
    Line(head, head - back + side, lineWidth, color);
    Line(head, head - back - side, lineWidth, color);
}

// As sec. 11.3: the barbs are found in pixels at the projected tip, then lifted back to 3-D at the
// tip's depth, so they are depth-tested like the shaft yet always look like a flat 2-D head.
void ArrowV(vec3 base, vec3 v, const mat4 &modelview, const mat4 &persp, vec3 color, float lineWidth,
            float headSize) {
    Drawer &drawer = CurrentDrawer();
    mat4 oldView = drawer.View(), fullview = persp * modelview;
    drawer.SetView(fullview);
    vec3 tip = base + v;
    drawer.Line(base, tip, lineWidth, color, color, 1);
    int2 size = drawer.Viewport();
    int w = size.i1, h = size.i2;
    float zTip = 0;
    vec4 clipTip = fullview * vec4(tip, 1), clipBase = fullview * vec4(base, 1);
    vec2 sTip = ScreenPoint(tip, fullview, w, h, &zTip), sBase = ScreenPoint(base, fullview, w, h);
    vec2 d = sTip - sBase;
    if (headSize > 0 && clipTip.w > 0 && clipBase.w > 0 && length(d) > 0) {
        vec2 back = normalize(d) * headSize, side(-back.y / 2, back.x / 2);
        mat4 inverse = Inverse(fullview);
        for (vec2 barb : {sTip - back + side, sTip - back - side}) {
            vec4 q = inverse * vec4(2 * barb.x / w - 1, 2 * barb.y / h - 1, zTip, 1);
            drawer.Line(tip, Vec3(q) / q.w, lineWidth, color, color, 1);
        }
    }
    drawer.SetView(oldView);
}

}  // namespace abinitio

// ch20_wireframe.cpp — Line-on-Polygon Shading (book section 20.2, after Bærentzen et al. and Wolff)
// A torus whose triangles are shaded and outlined in ONE pass: the geometry shader maps each triangle's
// vertices to pixels through the perspective and viewport matrices, computes the three screen-space
// altitudes with the law of cosines, and gives vertex i the distance triple with its altitude in place i
// (noperspective, so the rasterizer interpolates it linearly in the screen). The pixel shader takes the
// smallest of the three as the distance to the nearest edge and blends line and shade with smoothstep,
// so lines are a fixed width in pixels and there is no z-fighting (no second pass, no depth offset).
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "kit/Torus.h"
#include "kit/WireframeScene.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const vec3 background(1, 1, 1), surfaceColor(.35f, .6f, 1);

const char *vertexShader = R"(
    #version 410 core
    in vec3 point, normal;
    uniform mat4 modelview;
    out vec3 vPoint, vNormal;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;  // rotation and translation only
    }
)";

const char *geometryShader = R"(
    #version 410 core
    layout (triangles) in;
    layout (triangle_strip, max_vertices = 3) out;
    uniform mat4 persp, viewport;
    in vec3 vPoint[], vNormal[];
    centroid out vec3 gPoint, gNormal;
    noperspective out vec3 gEdgeDistance;
    // Pixel position of a clip-space point.
    vec2 ScreenPoint(vec4 h) { return (viewport * vec4(h.xyz / h.w, 1)).xy; }
    void main() {
        vec2 s0 = ScreenPoint(persp * vec4(vPoint[0], 1));
        vec2 s1 = ScreenPoint(persp * vec4(vPoint[1], 1));
        vec2 s2 = ScreenPoint(persp * vec4(vPoint[2], 1));
        float a = length(s2 - s1), b = length(s2 - s0), c = length(s1 - s0);
        float alpha = acos(clamp((b * b + c * c - a * a) / (2 * b * c), -1, 1));
        float beta = acos(clamp((a * a + c * c - b * b) / (2 * a * c), -1, 1));
        float ha = abs(c * sin(beta));   // p0 to line p1p2
        float hb = abs(c * sin(alpha));  // p1 to line p0p2
        float hc = abs(b * sin(alpha));  // p2 to line p0p1
        vec3 eDists[3] = vec3[3](vec3(ha, 0, 0), vec3(0, hb, 0), vec3(0, 0, hc));
        for (int i = 0; i < 3; i++) {
            gPoint = vPoint[i];
            gNormal = vNormal[i];
            gl_Position = persp * vec4(gPoint, 1);
            gEdgeDistance = eDists[i];
            EmitVertex();
        }
        EndPrimitive();
    }
)";

const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 gPoint, gNormal;
    noperspective in vec3 gEdgeDistance;
    uniform int mode = 0;  // 0: lines over shading, 1: lines only, 2: hidden line
    uniform float width = 1, transition = 1;
    uniform vec3 color, light = vec3(-1, 2, 3);
    out vec4 pColor;
    void main() {
        float minD = min(min(gEdgeDistance[0], gEdgeDistance[1]), gEdgeDistance[2]);
        float t = smoothstep(width, width + transition, minD);
        if (mode == 1) { pColor = vec4(0, 0, 0, 1 - t); return; }
        if (mode == 2) { pColor = vec4(t, t, t, 1); return; }
        vec3 N = normalize(gNormal), L = normalize(light - gPoint), E = normalize(gPoint);
        float d = abs(dot(N, L)), s = pow(max(0, dot(reflect(L, N), E)), 40);
        vec4 shade = vec4(clamp((.2 + .7 * d) * color + .3 * s, 0, 1), 1);
        pColor = mix(vec4(0, 0, 0, 1), shade, t);
    }
)";

class Wireframe : public Demo {
public:
    // A 24 x 12 torus: coarse enough that the outlines leave the shading visible.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, nullptr, &geometryShader, &pixelShader));
        if (!program) return Fail("wireframe shaders: " + LastShaderError());
        std::vector<vec3> points, normals;
        std::vector<int3> triangles;
        wireframe_scene::WireframeTorus(points, normals, triangles);
        count = int(triangles.size()) * 3;
        vao.Create();
        size_t pSize = points.size() * sizeof(vec3);
        vbo.Create(GL_ARRAY_BUFFER, nullptr, 2 * pSize);
        glBufferSubData(GL_ARRAY_BUFFER, 0, pSize, points.data());
        glBufferSubData(GL_ARRAY_BUFFER, pSize, pSize, normals.data());
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "normal", 3, 0, pSize);
        ebo.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        glBindVertexArray(0);
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        int mode = VariantIs("lines-only") ? 1 : VariantIs("hidden-line") ? 2 : 0;
        // Lines only: every edge shows, so no depth test, and the lines' alpha blends them smoothly.
        if (mode == 1) {
            glDisable(GL_DEPTH_TEST);
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        } else
            glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        // The viewport matrix takes NDC to pixels, so width is in pixels whatever the window size.
        SetUniform(program, "viewport", Viewport(0, 0, float(Width()), float(Height())));
        SetUniform(program, "width", lineWidth);
        SetUniform(program, "mode", mode);
        SetUniform(program, "color", surfaceColor);
        vao.Bind();
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glDisable(GL_BLEND);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == '=') lineWidth = std::min(lineWidth + .5f, 8.f);
        if (key == '-') lineWidth = std::max(lineWidth - .5f, 0.f);
    }

private:
    Program program;
    VertexArray vao;
    Buffer vbo, ebo;
    int count = 0;
    float lineWidth = 1;  // half the line's width in pixels: the distance at which the blend starts
    Camera camera = wireframe_scene::StartCamera();
};

ABINITIO_DEMO(Wireframe,
              {.id = "wireframe",
               .chapter = 20,
               .section = "20.2",
               .title = "Line-on-polygon shading: one-pass wireframe from screen-space edge distances",
               .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly; +/-: line width",
               .variants = {
                   {"lines-only", "depth test off, (0,0,0,1-t) blended: all edges, front and back"},
                   {"hidden-line", "depth test on, (t,t,t,1): polygons hide the edges behind them"}}});

}  // namespace

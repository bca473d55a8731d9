// ch19_tess_mesh.cpp — Tessellation of a Triangle Mesh (book section 19.7)
// Keenan Crane's "Spot" cow (assets/meshes/spot) sent to the GPU as GL_PATCHES of 3 vertices. The
// vertex shader merely passes object-space points and normals on; the control shader sets the levels
// (and, in the cut variants, discards the near half's patches by giving them level 0, which opens the
// mesh); the evaluation shader (triangles, fractional_odd_spacing) blends the three corners with
// gl_TessCoord's barycentric weights and displaces the point along the normal by a bumpy, never
// negative amount, tilting the normal by the displacement's gradient. Displacement changes the
// silhouette, which bump mapping cannot. The evaluation shader also sees the whole triangle, so it
// decides there whether the triangle faces away from the eye and, if so, reverses the normal: back
// faces are lit in one pass, not the two passes (cull, flip, redraw) of the classic method.
// Variants (Tab): flat — zero displacement: the plain mesh's silhouette; open — undisplaced, the near
// half cut away so the inside (back faces) shows, lit by the one-pass reversal; unlit-backs — the same
// opening without the reversal: back faces turn away from the light and show dark (the book's figure 19-11,
// left). Keys: drag rotates, shift-drag moves, wheel dollies; + / - : more / less displacement; [ / ] :
// tessellation level down / up (1..16); B toggles the back-face reversal.
#include <algorithm>
#include <cstdio>
#include <string>

#include "abinitio/Camera.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Mesh.h"
#include "abinitio/Texture.h"

using namespace abinitio;

namespace {
const vec3 background(.95f, .95f, .93f), cowColor(.9f, .6f, .3f);
constexpr float kDisplacement = .05f;

const char *vShader = R"(#version 410 core
    in vec3 point, normal;
    out vec3 vPoint, vNormal;
    void main() { vPoint = point; vNormal = normal; })";

// One invocation per corner passes it on; the first sets the patch's levels (0 culls it).
const char *tcShader = R"(#version 410 core
    layout (vertices = 3) out;
    in vec3 vPoint[], vNormal[];
    out vec3 tcPoint[], tcNormal[];
    uniform float level = 4;
    uniform bool cut = false;
    void main() {
        tcPoint[gl_InvocationID] = vPoint[gl_InvocationID];
        tcNormal[gl_InvocationID] = vNormal[gl_InvocationID];
        if (gl_InvocationID == 0) {
            float x = (vPoint[0].x + vPoint[1].x + vPoint[2].x) / 3;
            float l = cut && x < 0 ? 0 : level;
            gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = l;
            gl_TessLevelInner[0] = l;
        }
    })";

// Barycentric blend of the corners, displaced along the normal; the triangle's facing, from its
// undisplaced eye-space corners, decides whether the normal is reversed. With perspective the test is
// the triangle's normal against the direction to a corner (the book's cross(...).z < 0 holds for an
// orthographic view).
const char *teShader = R"(#version 410 core
    layout (triangles, fractional_odd_spacing, ccw) in;
    in vec3 tcPoint[], tcNormal[];
    centroid out vec3 tePoint, teNormal;
    uniform mat4 modelview, persp;
    uniform float displacement = .05, frequency = 18;
    uniform bool reverseBackFaces = true;
    void main() {
        vec3 p = vec3(0), n = vec3(0);
        for (int i = 0; i < 3; i++) {
            float f = gl_TessCoord[i];
            p += f * tcPoint[i];
            n += f * tcNormal[i];
        }
        n = normalize(n);
        // d = displacement * (1 + sin sin sin) / 2 is in [0, displacement]: the surface only grows
        vec3 s = sin(frequency * p), c = cos(frequency * p);
        float d = displacement * .5 * (1 + s.x * s.y * s.z);
        vec3 grad = displacement * .5 * frequency * vec3(c.x * s.y * s.z, s.x * c.y * s.z, s.x * s.y * c.z);
        vec3 nd = normalize(n - (grad - dot(grad, n) * n));
        p += d * n;
        vec3 e0 = (modelview * vec4(tcPoint[0], 1)).xyz, e1 = (modelview * vec4(tcPoint[1], 1)).xyz,
             e2 = (modelview * vec4(tcPoint[2], 1)).xyz;
        bool backfacing = dot(cross(e1 - e0, e2 - e0), e0) > 0;
        if (backfacing && reverseBackFaces) nd = -nd;
        tePoint = (modelview * vec4(p, 1)).xyz;
        teNormal = (modelview * vec4(nd, 0)).xyz;
        gl_Position = persp * vec4(tePoint, 1);
    })";

// One-sided Phong: a normal turned away from the light gets ambient light only.
const char *pShader = R"(#version 410 core
    centroid in vec3 tePoint, teNormal;
    out vec4 pColor;
    uniform vec3 color = vec3(.9, .6, .3), light = vec3(-1, 2, 3);
    void main() {
        vec3 N = normalize(teNormal), L = normalize(light - tePoint), E = normalize(-tePoint);
        float d = max(0, dot(N, L)), s = dot(N, L) > 0 ? .3 * pow(max(0, dot(reflect(-L, N), E)), 30) : 0;
        pColor = vec4(min(vec3(1), (.1 + .85 * d) * color + s), 1);
    })";

class TessMesh : public Demo {
public:
    bool Init() override {
        std::string error, file = FindAsset("meshes/spot/spot_triangulated.obj");
        if (file.empty()) return Fail("assets/meshes/spot/spot_triangulated.obj not found");
        if (!mesh.Read(file, &error)) return Fail(error);
        program.Reset(LinkProgramViaCode(&vShader, &tcShader, &teShader, nullptr, &pShader));
        if (!program) return Fail("cannot build the tessellation shaders");
        // points, then normals, in one buffer; triangles as the patches' corners
        vao.Create();
        size_t n = mesh.points.size() * sizeof(vec3);
        vbo.Create(GL_ARRAY_BUFFER, nullptr, 2 * n);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(n), mesh.points.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(n), GLsizeiptr(n), mesh.normals.data());
        ebo.Create(GL_ELEMENT_ARRAY_BUFFER, mesh.triangles.data(), mesh.triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "normal", 3, 0, n);
        glBindVertexArray(0);
        VariantChanged();
        return true;
    }
    void VariantChanged() override {
        // the opened variants are undisplaced, so only the lighting of the inside differs
        displacement = Variant().empty() ? kDisplacement : 0;
        reverse = !VariantIs("unlit-backs");
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // One pass over every triangle as a patch.
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "level", float(level));
        SetUniform(program, "cut", VariantIs("open") || VariantIs("unlit-backs"));
        SetUniform(program, "displacement", displacement);
        SetUniform(program, "reverseBackFaces", reverse);
        SetUniform(program, "color", cowColor);
        vao.Bind();
        glPatchParameteri(GL_PATCH_VERTICES, 3);
        glDrawElements(GL_PATCHES, GLsizei(3 * mesh.triangles.size()), GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glDisable(GL_DEPTH_TEST);
        char text[100];
        std::snprintf(text, sizeof(text), "%zu triangles at level %d, displacement %.3f, back faces %s",
                      mesh.triangles.size(), level, double(displacement), reverse ? "reversed" : "unlit");
        status = text;
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (down)
            camera.MouseDown(x, y, mods & ModShift, mods & ModControl, button == MouseRight);
        else
            camera.MouseUp();
    }
    void MouseMove(float x, float y, int mods) override {
        if (camera.down) camera.MouseDrag(x, y, mods & ModShift);
    }
    void MouseWheel(float spin, int mods) override { camera.MouseWheel(spin, mods & ModShift); }
    void Key(int key, int) override {
        if (key == '=' || key == Key::KeypadAdd) displacement = std::min(.2f, displacement + .01f);
        if (key == '-' || key == Key::KeypadSubtract)
            displacement = std::max(0.f, displacement - .01f);
        if (key == '[') level = std::max(1, level - 1);
        if (key == ']') level = std::min(16, level + 1);
        if (key == 'B') reverse = !reverse;
    }

private:
    Camera camera{1, 1, vec3(15, 145, 0), vec3(0, 0, -5), 30};
    Mesh mesh;  // reads and standardises the file; drawn here with the tessellation shaders
    Program program;
    VertexArray vao;
    Buffer vbo, ebo;
    int level = 4;
    float displacement = kDisplacement;
    bool reverse = true;
};

ABINITIO_DEMO(TessMesh,
              {.id = "tess-mesh",
               .chapter = 19,
               .section = "19.7",
               .title = "Triangle mesh tessellated, displaced along its normals, back faces lit in one pass",
               .keys = "drag: rotate; shift-drag: move; wheel: dolly; + / -: displacement; [ / ]: level; "
                       "B: back-face reversal; Tab: next variant",
               .variants = {
                   {"flat", "zero displacement: the plain mesh's silhouette"},
                   {"open", "the near half cut away: the inside (back faces) lit by the one-pass reversal"},
                   {"unlit-backs", "the same opening without the reversal: back faces dark"}}});

}  // namespace

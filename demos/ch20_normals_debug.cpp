// ch20_normals_debug.cpp — An Aid for Debugging (book section 20.4)
// A shaded torus with diagnostics drawn by a geometry shader from the same, untransformed triangles:
// each triangle's outline (green) and, from its centre, the face normal the GPU computes from its three
// points (yellow), emitted as line strips. What is drawn is the state of the GLSL program, not a CPU
// emulation: along the silhouette the short normals stick out of the surface.
// The mesh's own vertex normals can be drawn beside the computed ones: a wrong input normal stands out.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "kit/Torus.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const vec3 background(.18f, .2f, .24f), surfaceColor(.62f, .45f, .4f);

// Shared by both programs: object-space point and normal.
const char *vertexShader = R"(
    #version 410 core
    in vec3 point, normal;
    out vec3 vPoint, vNormal;
    void main() { vPoint = point; vNormal = normal; }
)";

// The shaded surface (a pass-through geometry shader would do nothing; this program has none).
const char *surfaceVertexShader = R"(
    #version 410 core
    in vec3 point, normal;
    uniform mat4 modelview, persp;
    centroid out vec3 vPoint, vNormal;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";

const char *surfacePixelShader = R"(
    #version 410 core
    centroid in vec3 vPoint, vNormal;
    uniform vec3 color, light = vec3(-1, 2, 3);
    out vec4 pColor;
    void main() {
        vec3 N = normalize(vNormal), L = normalize(light - vPoint);
        pColor = vec4((.2 + .7 * abs(dot(N, L))) * color, 1);
    }
)";

// The book's diagnostic shader, with switches and the input normals added.
const char *geometryShader = R"(
    #version 410 core
    layout (triangles) in;
    layout (line_strip, max_vertices = 14) out;
    uniform mat4 view;  // persp * modelview
    uniform bool outlines = true, faceNormals = true, vertexNormals = false;
    uniform float normalLength = .12;
    in vec3 vPoint[], vNormal[];
    out vec3 gColor;
    void Line(vec3 p1, vec3 p2, vec3 color) {
        gl_Position = view * vec4(p1, 1); gColor = color; EmitVertex();
        gl_Position = view * vec4(p2, 1); gColor = color; EmitVertex();
        EndPrimitive();
    }
    void main() {
        vec3 a = vPoint[0], b = vPoint[1], c = vPoint[2], cen = (a + b + c) / 3;
        vec3 nrm = normalize(cross(b - a, c - b)), grn = vec3(0, 1, 0), yel = vec3(1, 1, 0), mag = vec3(1, 0, 1);
        if (outlines) { Line(a, b, grn); Line(b, c, grn); Line(c, a, grn); }
        if (faceNormals) Line(cen, cen + normalLength * nrm, yel);
        if (vertexNormals)
            for (int i = 0; i < 3; i++) Line(vPoint[i], vPoint[i] + normalLength * normalize(vNormal[i]), mag);
    }
)";

const char *pixelShader = R"(
    #version 410 core
    in vec3 gColor;
    out vec4 pColor;
    void main() { pColor = vec4(gColor, 1); }
)";

class NormalsDebug : public Demo {
public:
    // A 16 x 8 torus, coarse enough that each triangle's outline and normal can be seen.
    bool Init() override {
        surface.Reset(LinkProgramViaCode(&surfaceVertexShader, &surfacePixelShader));
        debug.Reset(LinkProgramViaCode(&vertexShader, nullptr, nullptr, &geometryShader, &pixelShader));
        if (!surface || !debug) return Fail("normals-debug shaders: " + LastShaderError());
        std::vector<vec3> points, normals;
        std::vector<int3> triangles;
        Torus(16, 8, 1, .4f, points, normals, triangles);
        count = int(triangles.size()) * 3;
        vao.Create();
        size_t pSize = points.size() * sizeof(vec3);
        vbo.Create(GL_ARRAY_BUFFER, nullptr, 2 * pSize);
        glBufferSubData(GL_ARRAY_BUFFER, 0, pSize, points.data());
        glBufferSubData(GL_ARRAY_BUFFER, pSize, pSize, normals.data());
        // Both programs read the same attributes; bind them at the same locations.
        for (GLuint p : {surface.Id(), debug.Id()}) {
            VertexAttribPointer(p, "point", 3, 0, size_t(0));
            VertexAttribPointer(p, "normal", 3, 0, pSize);
        }
        ebo.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        glBindVertexArray(0);
        ApplyVariant();
        return true;
    }
    void VariantChanged() override { ApplyVariant(); }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        vao.Bind();
        if (shaded) {
            // Pushed back a little so the outlines, drawn at the same depth, win (this is two passes).
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1, 1);
            glUseProgram(surface);
            SetUniform(surface, "modelview", camera.modelview);
            SetUniform(surface, "persp", camera.persp);
            SetUniform(surface, "color", surfaceColor);
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
        glUseProgram(debug);
        SetUniform(debug, "view", camera.fullview);
        SetUniform(debug, "outlines", outlines);
        SetUniform(debug, "faceNormals", faceNormals);
        SetUniform(debug, "vertexNormals", vertexNormals);
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'O') outlines = !outlines;
        if (key == 'N') faceNormals = !faceNormals;
        if (key == 'V') vertexNormals = !vertexNormals;
        if (key == 'S') shaded = !shaded;
    }

private:
    Program surface, debug;
    VertexArray vao;
    Buffer vbo, ebo;
    int count = 0;
    bool outlines = true, faceNormals = true, vertexNormals = false, shaded = true;
    Camera camera{1, 1, vec3(30, 15, 0), vec3(0, 0, -6), 30};
    // Each variant starts from its own switches.
    void ApplyVariant() {
        outlines = faceNormals = shaded = true;
        vertexNormals = VariantIs("vertex-normals");
    }
};

ABINITIO_DEMO(
    NormalsDebug,
    {.id = "normals-debug",
     .chapter = 20,
     .section = "20.4",
     .title = "An aid for debugging: triangle outlines and normals from a geometry shader",
     .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly; O: outlines; N: face normals; "
             "V: vertex normals; S: shaded surface",
     .variants = {{"vertex-normals", "also the mesh's own vertex normals (magenta), to compare"}}});

}  // namespace

// ch20_silhouette.cpp — Silhouette Edges (book section 20.2, its exercise: silhouette edges only)
// Spot the cow, shaded, with its silhouette drawn by a geometry shader that receives each triangle with
// its three neighbours (glDrawElements(GL_TRIANGLES_ADJACENCY, ...), six indices per triangle from
// TriangleAdjacency). An edge is on the silhouette when this triangle faces the eye and the neighbour
// across the edge does not; the front triangle alone emits it (so each edge is drawn once), as a quad
// a fixed number of pixels wide (through the viewport matrix), lengthened by half its width so
// consecutive segments join, and pulled slightly toward the eye so the surface beside it cannot hide it.
// The OBJ's vertices are split along uv seams; adjacency needs the surface, so the points are welded.
// Differs from the book: wide lines are not in the core profile, so each silhouette edge is a quad.
// Keys and variants: see the registration below.
#include <algorithm>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Mesh.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/Texture.h"

using namespace abinitio;

namespace {

const char *meshFile = "meshes/spot/spot_triangulated.obj";
const vec3 background(.95f, .95f, .93f), surfaceColor(.55f, .75f, 1), lineColor(0, 0, 0);

const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    uniform mat4 modelview;
    out vec3 vPoint;
    void main() { vPoint = (modelview * vec4(point, 1)).xyz; }
)";

// Adjacency order: 0, 2, 4 are the triangle; 1, 3, 5 the far vertices of the neighbours on edges
// 0-2, 2-4, 4-0.
const char *geometryShader = R"(
    #version 410 core
    layout (triangles_adjacency) in;
    layout (triangle_strip, max_vertices = 12) out;
    uniform mat4 persp, viewport;
    uniform float width = 3, pull = .985;
    in vec3 vPoint[];
    // Faces the eye (at the origin of eye space) when counter-clockwise as seen from it.
    bool Front(vec3 a, vec3 b, vec3 c) { return dot(cross(b - a, c - a), -a) > 0; }
    vec2 Screen(vec4 h) { return (viewport * vec4(h.xyz / h.w, 1)).xy; }
    // Clip-space point at pixel s with the depth and w of clip-space point h.
    vec4 Unscreen(vec2 s, vec4 h) {
        vec2 ndc = (inverse(viewport) * vec4(s, 0, 1)).xy;
        return vec4(ndc * h.w, h.z, h.w);
    }
    void Edge(vec3 a, vec3 b) {
        vec4 ha = persp * vec4(a * pull, 1), hb = persp * vec4(b * pull, 1);
        vec2 sa = Screen(ha), sb = Screen(hb), d = sb - sa;
        if (length(d) < 1e-4) return;
        d = normalize(d) * width / 2;
        vec2 n = vec2(-d.y, d.x);
        gl_Position = Unscreen(sa - d + n, ha); EmitVertex();
        gl_Position = Unscreen(sa - d - n, ha); EmitVertex();
        gl_Position = Unscreen(sb + d + n, hb); EmitVertex();
        gl_Position = Unscreen(sb + d - n, hb); EmitVertex();
        EndPrimitive();
    }
    void main() {
        vec3 v[6];
        for (int i = 0; i < 6; i++) v[i] = vPoint[i];
        if (!Front(v[0], v[2], v[4])) return;
        for (int e = 0; e < 3; e++) {
            int a = 2 * e, b = (2 * e + 2) % 6, far = 2 * e + 1;
            // A boundary edge (no neighbour: far is this triangle's own third vertex) is an outline too.
            bool boundary = v[far] == v[(2 * e + 4) % 6];
            if (boundary || !Front(v[b], v[a], v[far])) Edge(v[a], v[b]);
        }
    }
)";

const char *pixelShader = R"(
    #version 410 core
    uniform vec3 color;
    out vec4 pColor;
    void main() { pColor = vec4(color, 1); }
)";

class Silhouette : public Demo {
public:
    // Reads the cow for shading, and welds its points into a second, adjacency-indexed buffer.
    bool Init() override {
        std::string path = FindAsset(meshFile), error;
        if (path.empty()) return Fail(std::string("cannot find asset ") + meshFile);
        if (!mesh.Read(path, &error)) return Fail(error);
        mesh.style.color = surfaceColor;
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, nullptr, &geometryShader, &pixelShader));
        if (!program) return Fail("silhouette shaders: " + LastShaderError());
        std::vector<int> remap;
        int n = WeldPoints(mesh.points, remap);
        std::vector<vec3> welded(n);
        for (size_t i = 0; i < remap.size(); i++) welded[remap[i]] = mesh.points[i];
        std::vector<int> adjacency = TriangleAdjacency(RemapTriangles(mesh.triangles, remap));
        count = int(adjacency.size());
        vao.Create();
        vbo.Create(GL_ARRAY_BUFFER, welded.data(), welded.size() * sizeof(vec3));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        ebo.Create(GL_ELEMENT_ARRAY_BUFFER, adjacency.data(), adjacency.size() * sizeof(int));
        glBindVertexArray(0);
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        bool linesOnly = VariantIs("lines-only");
        // Lines only: the surface still writes depth, so hidden silhouettes stay hidden.
        if (linesOnly) glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        mesh.Display(camera);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "viewport", Viewport(0, 0, float(Width()), float(Height())));
        SetUniform(program, "width", lineWidth);
        SetUniform(program, "color", lineColor);
        vao.Bind();
        glDrawElements(GL_TRIANGLES_ADJACENCY, count, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == '=') lineWidth = std::min(lineWidth + 1, 12.f);
        if (key == '-') lineWidth = std::max(lineWidth - 1, 1.f);
    }

private:
    Mesh mesh;
    Program program;
    VertexArray vao;
    Buffer vbo, ebo;
    int count = 0;
    float lineWidth = 3;  // pixels
    Camera camera{1, 1, vec3(15, 145, 0), vec3(0, 0, -5), 30};
};

ABINITIO_DEMO(Silhouette,
              {.id = "silhouette",
               .chapter = 20,
               .section = "20.2",
               .title = "Silhouette edges from GL_TRIANGLES_ADJACENCY, drawn as thick quads",
               .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly; +/-: line width",
               .variants = {
                   {"lines-only", "the silhouette alone; the surface only hides what is behind it"}}});

}  // namespace

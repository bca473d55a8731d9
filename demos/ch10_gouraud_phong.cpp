// ch10_gouraud_phong.cpp — Figure 10-5: Gouraud (left) and Phong (right) shading (book section 10.1)
// Two spheres of the same low resolution (12 slices, 8 stacks), the same material with a sharp
// specular, under the same local light, side by side in two viewports of one window. Left: Gouraud
// shading — Phong's lighting evaluated per vertex in the vertex shader and the colour interpolated,
// so the highlight is dim and polygonal (it falls between vertices). Right: Phong shading — the normal
// interpolated and re-unitized per pixel, so the highlight is round and bright.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"

using namespace abinitio;

namespace {

// Phong's lighting model (sec 10.1), shared by both programs: C = a Cd + d Cd + s Cs, with R the light
// vector reflected about N and E the eye vector; p and n in eye space, the eye at the origin.
const char *lighting = R"(
    uniform vec3 lightPos;                  // local light, eye space
    uniform vec3 color = vec3(.25, .45, .95);
    uniform float a = .15, kd = .8, ks = 1, k = 60;
    vec3 Shade(vec3 p, vec3 n) {
        vec3 N = normalize(n), L = normalize(lightPos - p), E = normalize(p);
        vec3 R = reflect(L, N);             // reflect() flips L, so R.E is positive at the highlight
        float d = kd * max(0, dot(N, L));
        float s = ks * pow(max(0, dot(R, E)), k);
        return clamp(a * color + d * color + s * vec3(1), 0, 1);
    }
)";

// Gouraud: the vertex shader shades; the rasterizer interpolates the colour.
const char *gouraudVertex = R"(
    centroid out vec3 vColor;
    void main() {
        vec3 p = (modelview * vec4(point, 1)).xyz;
        vColor = Shade(p, (modelview * vec4(normal, 0)).xyz);
        gl_Position = persp * vec4(p, 1);
    }
)";
const char *gouraudPixel = R"(
    centroid in vec3 vColor;
    out vec4 pColor;
    void main() { pColor = vec4(vColor, 1); }
)";

// Phong: the rasterizer interpolates point and normal; the pixel shader shades.
const char *phongVertex = R"(
    centroid out vec3 vPoint, vNormal;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";
const char *phongPixel = R"(
    centroid in vec3 vPoint, vNormal;
    out vec4 pColor;
    void main() { pColor = vec4(Shade(vPoint, vNormal), 1); }
)";

const char *vertexHeader = R"(
    #version 410 core
    in vec3 point, normal;
    uniform mat4 modelview, persp;
)";

// Links vertex code (after the common header, with lighting if shadeInVertex) and pixel code (with
// lighting otherwise); 0 on failure.
GLuint BuildProgram(const char *vertexBody, const char *pixelBody, bool shadeInVertex) {
    std::string vs = std::string(vertexHeader) + (shadeInVertex ? lighting : "") + vertexBody;
    std::string ps = std::string("#version 410 core\n") + (shadeInVertex ? "" : lighting) + pixelBody;
    const char *v = vs.c_str(), *p = ps.c_str();
    return LinkProgramViaCode(&v, &p);
}

// A unit UV sphere: points (which are also the normals) and outward-facing, counter-clockwise triangles.
void UVSphere(int slices, int stacks, std::vector<vec3> &points, std::vector<int3> &triangles) {
    for (int i = 0; i <= stacks; i++)
        for (int j = 0; j <= slices; j++) {
            float lat = Radians(-90 + 180.f * i / stacks), lon = Radians(360.f * j / slices);
            points.push_back(
                vec3(std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon)));
        }
    auto id = [slices](int i, int j) { return i * (slices + 1) + j; };
    for (int i = 0; i < stacks; i++)
        for (int j = 0; j < slices; j++) {
            int a = id(i, j), b = id(i, j + 1), c = id(i + 1, j + 1), d = id(i + 1, j);
            if (i > 0) triangles.push_back(int3(a, b, c));           // a, b coincide at the south pole
            if (i < stacks - 1) triangles.push_back(int3(a, c, d));  // c, d coincide at the north pole
        }
}

class GouraudPhong : public Demo {
public:
    bool Init() override {
        gouraud.Reset(BuildProgram(gouraudVertex, gouraudPixel, true));
        phong.Reset(BuildProgram(phongVertex, phongPixel, false));
        if (!gouraud || !phong) return Fail("cannot build the shader programs");
        std::vector<vec3> points;
        std::vector<int3> triangles;
        UVSphere(12, 8, points, triangles);
        nTriangles = triangles.size();
        // The normal of a unit sphere at a point is the point, so one array serves as both.
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, points.data(), points.size() * sizeof(vec3));
        elements.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        for (GLuint program : {gouraud.Id(), phong.Id()}) {
            VertexAttribPointer(program, "point", 3, 0, size_t(0));
            VertexAttribPointer(program, "normal", 3, 0, size_t(0));
        }
        glBindVertexArray(0);
        return true;
    }
    // Each sphere gets half the window; the view angle widens when a half is taller than wide, so the
    // sphere always fits.
    void Resize(int width, int height) override {
        int half = std::max(1, width / 2);
        camera.Resize(half, height);
        float aspect = float(half) / height, halfAngle = Radians(15);
        camera.SetFOV(aspect < 1 ? 2 * Degrees(std::atan(std::tan(halfAngle) / aspect)) : 30);
    }
    void Display(double) override {
        glClearColor(.12f, .12f, .14f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        int half = Width() / 2;
        vao.Bind();
        // the same view and light in both halves, so only the shading differs
        for (int side = 0; side < 2; side++) {
            GLuint program = side == 0 ? gouraud : phong;
            glViewport(side * half, 0, half, Height());
            glUseProgram(program);
            SetUniform(program, "modelview", camera.modelview);
            SetUniform(program, "persp", camera.persp);
            SetUniform(program, "lightPos", vec3(-2, 2.5f, -1));
            SetUniform(program, "k", exponent);
            glDrawElements(GL_TRIANGLES, GLsizei(3 * nTriangles), GL_UNSIGNED_INT, nullptr);
        }
        glBindVertexArray(0);
        glViewport(0, 0, Width(), Height());
    }
    // Both halves share one camera, so a drag in the right half is taken relative to that half.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, LocalX(x), y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, LocalX(x), y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int mods) override {
        if (key == 'K') exponent = std::clamp(mods & ModShift ? exponent / 2 : exponent * 2, 5.f, 640.f);
    }

private:
    Program gouraud, phong;
    VertexArray vao;
    Buffer vertices, elements;
    size_t nTriangles = 0;
    float exponent = 60;  // sharp enough that the highlight is smaller than a facet
    // Looking slightly down on the sphere, turned so the highlight does not sit on a vertex.
    Camera camera{1, 1, vec3(10, 12, 0), vec3(0, 0, -4.5f), 30};

    // x relative to the half of the window it lies in.
    float LocalX(float x) const {
        int half = std::max(1, Width() / 2);
        return x < half ? x : x - half;
    }
};

ABINITIO_DEMO(GouraudPhong,
              {.id = "gouraud-phong",
               .chapter = 10,
               .section = "10.1",
               .title = "Gouraud (left) vs Phong (right) shading, figure 10-5",
               .keys = "drag in either half: rotate both spheres; wheel: dolly; K: sharper highlight, "
                       "shift-K: broader"});

}  // namespace

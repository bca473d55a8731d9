// ch19_tess_shapes.cpp — Exercise, section 19.2: a cylinder (Part A) and a torus (Part B) from a quad
// The sphere's evaluation shader with a different function of (u, v): one quad patch, tessellated
// (quads, equal_spacing), wraps u around an axis; for the cylinder v runs along the axis (an open tube
// of radius 1 from y = -1 to 1), for the torus v runs around the tube (radii 1 and .4). The normal
// comes from the same function, and the uvtest image, numbered 1-16, shows how (u, v) lands on each
// shape (the exercise's bonus: a texture other than Earth). Two-sided lighting lights the tube's
// inside as seen through its open ends. The title bar shows the level and the triangles that
// GL_PRIMITIVES_GENERATED counted (2 x level x level).
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <string>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Texture.h"
#include "kit/QuadPatch.h"
#include "kit/TessScenes.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// The book's no-op vertex shader: the evaluation shader makes every vertex.
const char *vertexShader = R"(
    #version 410 core
    void main() {
        gl_Position = vec4(0);
    }
)";

// The exercise's functions of (u, v): a = 2 pi u around the y-axis for both; z = -sin(a) so the
// texture reads left to right seen from outside, as on the sphere.
const char *tessEvalShader = R"(
    #version 410 core
    layout (quads, equal_spacing, ccw) in;
    uniform mat4 modelview, persp;
    uniform bool torus = false;
    uniform float R = 1, r = .4;   // the torus's ring and tube radii
    centroid out vec3 tePoint, teNormal;
    out vec2 teUv;
    void main() {
        teUv = gl_TessCoord.st;
        float pi = 3.141592, a = 2*pi*teUv.s, ca = cos(a), sa = -sin(a);
        vec3 p, n;
        if (torus) {
            float b = 2*pi*teUv.t, cb = cos(b), sb = sin(b);
            n = vec3(cb*ca, sb, cb*sa);       // around the tube
            p = vec3(R*ca, 0, R*sa)+r*n;
        }
        else {
            n = vec3(ca, 0, sa);              // out from the axis
            p = vec3(ca, -1+2*teUv.t, sa);
        }
        tePoint = (modelview*vec4(p, 1)).xyz;
        teNormal = (modelview*vec4(n, 0)).xyz;
        gl_Position = persp*vec4(tePoint, 1);
    }
)";

// Textured Phong shading, two-sided: the normal is turned toward the viewer.
const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 tePoint, teNormal;
    in vec2 teUv;
    out vec4 pColor;
    uniform sampler2D textureMap;
    uniform bool lines = false;
    uniform vec3 light;   // eye space
    uniform float a = .25, ks = .4, k = 40;
    void main() {
        if (lines) { pColor = vec4(1, .3, .1, 1); return; }
        vec3 N = normalize(teNormal), E = -normalize(tePoint);
        if (dot(N, E) < 0) N = -N;
        vec3 L = normalize(light-tePoint), R = reflect(-L, N);
        float d = max(0, dot(N, L)), s = ks*pow(max(0, dot(R, E)), k);
        vec3 color = texture(textureMap, teUv).rgb;
        pColor = vec4(clamp((a+d)*color+s, 0, 1), 1);
    }
)";

constexpr int kDefaultLevel = 32;  // 2048 triangles: a chord error under a pixel at this size
const vec3 kLight(-4, 5, 6);       // eye space: upper left, in front

class TessShapes : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, &tessEvalShader, nullptr, &pixelShader));
        if (!program) return Fail("cannot build the tessellation program");
        // The checkerboard default stands in if the image is missing (LoadTexture reports it).
        textureMap = LoadTexture(FindAsset("textures/uvtest.png"), 0);
        if (!textureMap) return Fail("cannot make the texture");
        patch.Create();
        return true;
    }
    void VariantChanged() override { patch.level = kDefaultLevel; }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(.2f, .22f, .26f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "torus", VariantIs("torus"));
        SetUniform(program, "light", kLight);
        SetUniform(program, "textureMap", 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, textureMap);
        status = patch.Draw(program, wireframe);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    // The level keys (- and =, shift halves or doubles) and W wireframe.
    void Key(int key, int mods) override {
        patch.Key(key, mods);
        if (key == 'W') wireframe = !wireframe;
    }

private:
    Program program;
    QuadPatch patch{kDefaultLevel};
    Texture textureMap;
    bool wireframe = false;
    // Tilted 25 degrees toward the viewer so the cylinder's open top and the torus's hole show.
    Camera camera = kit::tess_scenes::ShapesCamera();
};

ABINITIO_DEMO(TessShapes, {.id = "tess-shapes",
                           .chapter = 19,
                           .section = "19.2",
                           .title = "Tessellation exercise: a cylinder and a torus from a quad",
                           .keys = "- / =: tessellation level down / up (shift: halve / double; 1..64); W: "
                                   "wireframe; drag: rotate, shift-drag or right-drag: move; wheel: dolly",
                           .variants = {{"torus", "Part B: the torus (the default is Part A's cylinder)"}}});

}  // namespace

// ch14_bump_quad.cpp — Bump Mapping (book sections 14.1-14.5, figure 14-4)
// A height map of concentric waves that merge (two ripple sets, fading out so that the corners are
// flat), made on the CPU, turned into a normal map by GetNormals (sec 14.1: central differences,
// heights scaled by the depth incline), and applied to a quad: the pixel shader reads the bump
// normal B from the map (RGB = (n+1)/2, so n = 2 RGB - 1), transforms it by the quad's local frame
// U, V, N (sec 14.4's TransformToLocal; U and V per vertex from the points and uvs as sec 14.2-14.3
// compute them, via SetTangents) and Phong-shades with it. The quad has no more vertices than a flat
// one: only its shading shows the waves, which face the light on one side and turn away on the other.
// The light is a point light drawn as a red Disk, moved by the Mover (sec 11.2) as in the exercise
// of sec 11.5, and the lit slopes of the waves follow it.
// Differs from the book: the normal map stores z as (n.z+1)/2 too, so BumpNormal decodes all of it as 2b-1.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ImageOps.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/Texture.h"
#include "abinitio/Widgets.h"
#include "kit/BumpQuadScene.h"

using namespace abinitio;

namespace {

// Point, normal and the local u and v axes into eye space; uv passes through.
const char *vertexShader = R"(
    #version 410 core
    in vec3 point, normal, uAxis, vAxis;
    in vec2 uv;
    centroid out vec3 vPoint, vNormal, vUaxis, vVaxis;
    out vec2 vUv;
    uniform mat4 modelview, persp;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;
        vUaxis = (modelview * vec4(uAxis, 0)).xyz;
        vVaxis = (modelview * vec4(vAxis, 0)).xyz;
        vUv = uv;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";

// Sec 14.4: the bump normal from the map, taken into the local frame UVN, then Phong shading with a
// local light (eye space). mode 0: bump-mapped, 1: flat (N itself), 2: the normal map as colour.
const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 vPoint, vNormal, vUaxis, vVaxis;
    in vec2 vUv;
    out vec4 pColor;
    uniform sampler2D bumpMap;
    uniform vec3 light;            // eye space
    uniform vec3 color = vec3(.85, .72, .55);
    uniform int mode = 0;
    uniform float a = .12, ks = .4, k = 40;
    // The library's GetNormals stores all three of x, y, z as (n+1)/2 (the book's listing stores z
    // as n.z alone), so every channel maps back by 2c - 1.
    vec3 BumpNormal() {
        vec3 bumpV = texture(bumpMap, vUv).rgb;
        return normalize(2 * bumpV - 1);
    }
    // Transforms vector b by the reference frame u, v, n (its columns).
    vec3 TransformToLocal(vec3 b, vec3 u, vec3 v, vec3 n) {
        return normalize(b.x * u + b.y * v + b.z * n);
    }
    void main() {
        if (mode == 2) {
            pColor = vec4(texture(bumpMap, vUv).rgb, 1);
            return;
        }
        vec3 N = normalize(vNormal);
        vec3 n = N;
        if (mode == 0) n = TransformToLocal(BumpNormal(), normalize(vUaxis), normalize(vVaxis), N);
        vec3 E = -normalize(vPoint);           // point to eye (at the origin)
        if (dot(E, N) < 0) n = -n;             // seen from behind: light the side facing the eye
        vec3 L = normalize(light - vPoint);
        float d = max(0, dot(n, L));
        float s = ks * pow(max(0, dot(reflect(-L, n), E)), k);
        pColor = vec4(clamp((a + d) * color + s * vec3(1), 0, 1), 1);
    }
)";

constexpr int kMapSize = 256;
using namespace abinitio::kit::bump_quad_scene;  // kLightStart, StartCamera
constexpr float kDiskSize = 12;
constexpr float kDefaultIncline = .1f;

// The depth map: concentric waves about two centres (uv units), each fading out beyond about a third
// of the quad so the corners stay flat; heights 0..1 as grey. The same each time (no randomness).
Image WavesHeightField(int size) {
    const vec2 centres[] = {{.37f, .6f}, {.64f, .4f}};
    const float wavelength = .07f, reach = .42f, pi = 3.14159265f;
    Image image(size, size);
    for (int j = 0; j < size; j++)
        for (int i = 0; i < size; i++) {
            vec2 p((i + .5f) / size, (j + .5f) / size);
            float h = .5f;
            for (vec2 c : centres) {
                float r = length(p - c), t = std::clamp(r / reach, 0.f, 1.f);
                float fade = 1 - t * t * (3 - 2 * t);  // smoothstep down to 0 at reach
                h += .22f * fade * std::cos(2 * pi * r / wavelength);
            }
            uint8_t g = uint8_t(std::lround(255 * std::clamp(h, 0.f, 1.f)));
            uint8_t *px = image.At(i, j);
            px[0] = px[1] = px[2] = g;
            px[3] = 255;
        }
    return image;
}

class BumpQuad : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        heights = WavesHeightField(kMapSize);
        MakeQuad();
        VariantChanged();
        return true;
    }
    // Each variant starts with the light at its first place, unselected, and the default depth.
    void VariantChanged() override {
        light = kLightStart;
        mover.Unset();
        picked = nullptr;
        SetIncline(kDefaultIncline);
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(.16f, .17f, .2f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        vec4 h = camera.modelview * vec4(light, 1);
        SetUniform(program, "light", vec3(h.x, h.y, h.z));
        SetUniform(program, "mode", VariantIs("flat") ? 1 : VariantIs("normals") ? 2 : 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, normalMap);
        SetUniform(program, "bumpMap", 0);
        vao.Bind();
        glDrawArrays(GL_TRIANGLES, 0, 6);
        glBindVertexArray(0);
        // the light on top, so it can always be grabbed; a ring marks it when selected
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.fullview, Width(), Height());
        Disk(light, kDiskSize, vec3(1, 0, 0));
        if (mover.IsSet(&light)) Disk(light, kDiskSize + 10, vec3(1, 1, 1), 1, true);
    }
    // A mouse-down on the light's disk grabs it with the Mover; elsewhere it goes to the camera.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (!down) {
            if (picked == &camera) camera.MouseUp();
            mover.Up();
            picked = nullptr;
            return;
        }
        if (MouseOver(x, y, light, camera.fullview, Width(), Height())) {
            picked = &light;
            mover.Down(&light, x, y, camera.modelview, camera.persp, Width(), Height());
            return;
        }
        mover.Unset();
        picked = &camera;
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override {
        if (picked == &camera) CameraMove(camera, x, y, mods);
        if (picked == &light) mover.Drag(x, y, camera.modelview, camera.persp, Width(), Height());
    }
    // The wheel moves a selected light along the view; otherwise it dollies the camera.
    void MouseWheel(float spin, int mods) override { MoverOrCameraWheel(mover, camera, spin, mods); }
    // D deepens the bumps, shift-D flattens them (a new normal map from the same heights).
    void Key(int key, int mods) override {
        if (key == 'D') SetIncline(mods & ModShift ? incline / 1.25f : incline * 1.25f);
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices;
    Texture normalMap;
    Image heights;
    float incline = kDefaultIncline;
    vec3 light = kLightStart;
    Mover mover;
    void *picked = nullptr;  // &light, &camera or nullptr
    // Head on, the quad filling about 80 per cent of the window's height.
    Camera camera = StartCamera();

    // The normal map of the height field at depth incline d (sec 14.1), mipmapped.
    void SetIncline(float d) {
        incline = std::clamp(d, .005f, 2.f);
        normalMap = LoadTexture(GetNormals(heights, incline), 0, true);
    }
    // The quad (-1,-1)..(1,1) in z = 0 with uv (0,0)..(1,1), as two triangles of six vertices, each
    // with its normal and the U and V axes found from the points and uvs (sec 14.2-14.3).
    void MakeQuad() {
        std::vector<vec3> points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
        std::vector<vec2> uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
        std::vector<int3> triangles = {{0, 1, 2}, {3, 4, 5}};
        std::vector<vec3> normals(6, vec3(0, 0, 1)), uAxes, vAxes;
        SetTangents(points, uvs, triangles, uAxes, vAxes);
        struct Vertex {
            vec3 point, normal, u, v;
            vec2 uv;
        };
        std::vector<Vertex> data;
        for (int i = 0; i < 6; i++) data.push_back({points[i], normals[i], uAxes[i], vAxes[i], uvs[i]});
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, data.data(), data.size() * sizeof(Vertex));
        GLsizei stride = sizeof(Vertex);
        VertexAttribPointer(program, "point", 3, stride, offsetof(Vertex, point));
        VertexAttribPointer(program, "normal", 3, stride, offsetof(Vertex, normal));
        VertexAttribPointer(program, "uAxis", 3, stride, offsetof(Vertex, u));
        VertexAttribPointer(program, "vAxis", 3, stride, offsetof(Vertex, v));
        VertexAttribPointer(program, "uv", 2, stride, offsetof(Vertex, uv));
        glBindVertexArray(0);
    }
};

ABINITIO_DEMO(
    BumpQuad,
    {.id = "bump-quad",
     .chapter = 14,
     .section = "14.5",
     .title = "Bump-mapped quad: height map to normal map, lit by a movable light",
     .keys = "drag the light's disk: move it; wheel: move the selected light along the "
             "view (else dolly); drag elsewhere: rotate, shift-drag: move; D / shift-D: "
             "deeper / shallower bumps (the depth incline)",
     .variants = {
         {"flat", "the same quad without the bump map (normal N only)"},
         {"normals",
          "the normal map as colour (figure 14-4 middle; RGB = (n+1)/2, flat is (128, 128, 255))"}}});

}  // namespace

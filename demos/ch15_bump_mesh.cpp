// ch15_bump_mesh.cpp — Exercise: Bump-Mapped Mesh (book section 15.6, figures 15-2 and 15-3; the
// shaders of sec. 14.4)
// Keenan Crane's "Spot" cow (assets/meshes/spot) with its texture and a bump map. The U and V axes of
// every vertex are found from its triangles' points and uvs and averaged (sec. 14.2-14.3, the book's
// SetAxes, here SetTangents) and buffered after the points, normals and uvs. The bump map is made by
// GetNormals from a depth map (the book's GetNormals(depthPixels, w, h)); the depth map is paired with
// the texture: its darkness against the skin colour, blurred (kit/DepthFromTexture.h), so the patches,
// ears, eyes and hooves stand out in bas-relief. The pixel shader reads the bump normal (BumpNormal),
// takes it into the local frame U, V, N (TransformToLocal), Phong-shades with it and colours with the
// texture (texture unit 0, bump map unit 1). The light is the red disk: drag it (the Mover, sec. 11.2)
// and the relief shows as in figure 15-3.
// Differs from the book: Spot the cow, with a depth map derived from its texture, stands in for the teacup.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Mesh.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/PixelArrays.h"
#include "abinitio/Texture.h"
#include "abinitio/Widgets.h"
#include "kit/BumpMeshScene.h"
#include "kit/DepthFromTexture.h"
#include "kit/MeshScene.h"

using namespace abinitio;

namespace {

// Sec. 15.6: points, normals and the u and v axes into eye space; uv passes through.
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

// Sec. 14.4 / 15.6: the bump normal in the local frame UVN, Phong intensity from the light (eye space),
// times the texel. mode 0: bump-mapped, 1: plain (N itself), 2: the bump map as colour.
const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 vPoint, vNormal, vUaxis, vVaxis;
    in vec2 vUv;
    out vec4 pColor;
    uniform sampler2D textureMap, normalMap;
    uniform vec3 light;
    uniform int mode = 0;
    uniform float a = .15, kd = .85, ks = .35, k = 40;
    // Red and green map to [-1, 1], blue to [0, 1] (GetNormals of sec. 14.1).
    vec3 BumpNormal() {
        vec4 bumpV = texture(normalMap, vUv);
        return normalize(vec3(2 * bumpV.r - 1, 2 * bumpV.g - 1, bumpV.b));
    }
    // Transforms vector b by the reference frame u, v, n.
    vec3 TransformToLocal(vec3 b, vec3 u, vec3 v, vec3 n) {
        return normalize(b.x * u + b.y * v + b.z * n);
    }
    // Ambient, diffuse and specular intensity at eye-space point p with normal n.
    float PhongIntensity(vec3 p, vec3 n) {
        vec3 L = normalize(light - p), E = normalize(-p), R = reflect(-L, n);
        float d = max(0, dot(n, L)), s = dot(n, L) > 0 ? pow(max(0, dot(R, E)), k) : 0;
        return clamp(a + kd * d + ks * s, 0, 1);
    }
    void main() {
        if (mode == 2) {
            pColor = vec4(texture(normalMap, vUv).rgb, 1);
            return;
        }
        vec3 N = normalize(vNormal);
        vec3 n = mode == 0 ? TransformToLocal(BumpNormal(), normalize(vUaxis), normalize(vVaxis), N) : N;
        float intensity = PhongIntensity(vPoint, n);
        vec3 color = texture(textureMap, vUv).rgb;
        pColor = vec4(intensity * color, 1);
    }
)";

const char *meshFile = "meshes/spot/spot_triangulated.obj", *textureFile = "meshes/spot/spot_texture.png";
using kit::bump_mesh_scene::kLightEye;  // the light's first place, eye space
constexpr float kDiskSize = 12, kDefaultIncline = .1f;
constexpr int textureUnit = 0, normalUnit = 1;

class BumpMesh : public Demo {
public:
    bool Init() override {
        std::string error, path = FindAsset(meshFile), texPath = FindAsset(textureFile);
        if (path.empty() || texPath.empty())
            return Fail(std::string("cannot find ") + meshFile + " or its texture");
        if (!mesh.Read(path, &error)) return Fail(error);
        if (mesh.uvs.empty()) return Fail(path + ": the mesh has no uvs to bump-map through");
        Image texture;
        if (!ReadImage(texPath, texture, &error)) return Fail(error);
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        textureMap = LoadTexture(texture, textureUnit);
        Image depth = kit::DepthFromTexture(texture);
        depthPixels = kit::GreyTopRowFirst(depth);
        depthWidth = depth.width, depthHeight = depth.height;
        BufferVertices();
        VariantChanged();
        return true;
    }
    // Each variant starts with the light at its first place in the view, unselected, and the default depth.
    void VariantChanged() override {
        vec4 p = Inverse(camera.modelview) * vec4(kLightEye, 1);
        light = vec3(p.x, p.y, p.z);
        mover.Unset();
        picked = nullptr;
        SetIncline(kDefaultIncline);
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // Binds the texture and bump maps to their units (sec. 15.6 "Changes to Display") and draws.
    void Display(double) override {
        glClearColor(kit::mesh_scene::kBackground.x, kit::mesh_scene::kBackground.y,
                     kit::mesh_scene::kBackground.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        glActiveTexture(GL_TEXTURE0 + textureUnit);
        glBindTexture(GL_TEXTURE_2D, textureMap);
        SetUniform(program, "textureMap", textureUnit);
        glActiveTexture(GL_TEXTURE0 + normalUnit);
        glBindTexture(GL_TEXTURE_2D, normalMap);
        SetUniform(program, "normalMap", normalUnit);
        glActiveTexture(GL_TEXTURE0);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        vec4 h = camera.modelview * vec4(light, 1);
        SetUniform(program, "light", vec3(h.x, h.y, h.z));
        SetUniform(program, "mode", VariantIs("plain") ? 1 : VariantIs("normals") ? 2 : 0);
        vao.Bind();
        glDrawElements(GL_TRIANGLES, GLsizei(3 * mesh.triangles.size()), GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        // the light on top, so it can always be grabbed; a ring marks it when selected
        glDisable(GL_DEPTH_TEST);
        UseDrawShader(camera.fullview, Width(), Height());
        Disk(light, kDiskSize, vec3(1, 0, 0));
        if (mover.IsSet(&light)) Disk(light, kDiskSize + 10, vec3(1, 1, 1), 1, true);
        char text[80];
        std::snprintf(text, sizeof(text), "depth incline %.3f", double(incline));
        status = text;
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
        camera.MouseDown(x, y, mods & ModShift, mods & ModControl, button == MouseRight);
    }
    void MouseMove(float x, float y, int mods) override {
        if (picked == &camera) camera.MouseDrag(x, y, mods & ModShift);
        if (picked == &light) mover.Drag(x, y, camera.modelview, camera.persp, Width(), Height());
    }
    // The wheel moves a selected light along the view; otherwise it dollies the camera.
    void MouseWheel(float spin, int mods) override {
        if (mover.IsSet())
            mover.Wheel(spin, camera.modelview);
        else
            camera.MouseWheel(spin, mods & ModShift);
    }
    // D deepens the bumps, shift-D flattens them (a new bump map from the same depth map).
    void Key(int key, int mods) override {
        if (key == 'D') SetIncline(mods & ModShift ? incline / 1.25f : incline * 1.25f);
    }

private:
    Mesh mesh;  // reads and standardises the file (normals averaged per position); drawn here
    Program program;
    VertexArray vao;
    Buffer vertices, elements;
    Texture textureMap, normalMap;
    std::vector<unsigned char> depthPixels;  // grey, top row first, as stbi_load gives them
    int depthWidth = 0, depthHeight = 0;
    float incline = kDefaultIncline;
    vec3 light;  // world space
    Mover mover;
    void *picked = nullptr;  // &light, &camera or nullptr
    // Three-quarter front view of the cow, as the mesh demo's.
    Camera camera = kit::mesh_scene::StartCamera();

    // The bump map from the depth map at depth incline d (sec. 15.6: GetNormals, LoadTexture, delete[]).
    void SetIncline(float d) {
        incline = std::clamp(d, .005f, 1.f);
        unsigned char *normalPixels = GetNormals(depthPixels.data(), depthWidth, depthHeight, 1, incline);
        normalMap = LoadTexture(normalPixels, depthWidth, depthHeight, 3, normalUnit);
        ForgetPixelArray(normalPixels);
        delete[] normalPixels;
    }
    // Sec. 15.6: one buffer of points, normals, uvs, then the u and v axes; triangles in an element buffer.
    void BufferVertices() {
        std::vector<vec3> us, vs;
        SetTangents(mesh.points, mesh.uvs, mesh.triangles, us, vs);
        size_t nVrts = mesh.points.size(), sizePts = nVrts * sizeof(vec3), sizeTex = nVrts * sizeof(vec2);
        vao.Create();
        // the five arrays packed as the book's glBufferSubData calls place them, then sent at once
        std::vector<char> data(4 * sizePts + sizeTex);
        std::memcpy(data.data(), mesh.points.data(), sizePts);
        std::memcpy(data.data() + sizePts, mesh.normals.data(), sizePts);
        std::memcpy(data.data() + 2 * sizePts, mesh.uvs.data(), sizeTex);
        std::memcpy(data.data() + 2 * sizePts + sizeTex, us.data(), sizePts);
        std::memcpy(data.data() + 3 * sizePts + sizeTex, vs.data(), sizePts);
        vertices.Create(GL_ARRAY_BUFFER, data.data(), data.size());
        elements.Create(GL_ELEMENT_ARRAY_BUFFER, mesh.triangles.data(), mesh.triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "normal", 3, 0, sizePts);
        VertexAttribPointer(program, "uv", 2, 0, 2 * sizePts);
        VertexAttribPointer(program, "uAxis", 3, 0, 2 * sizePts + sizeTex);
        VertexAttribPointer(program, "vAxis", 3, 0, 3 * sizePts + sizeTex);
        glBindVertexArray(0);
    }
};

ABINITIO_DEMO(
    BumpMesh,
    {.id = "bump-mesh",
     .chapter = 15,
     .section = "15.6",
     .title = "Bump-mapped mesh: U/V axes per vertex, bump map from a depth map, movable light",
     .keys = "drag the light's disk: move it; wheel: move the selected light along the view (else "
             "dolly); drag elsewhere: rotate, shift-drag: move; D / shift-D: deeper / shallower "
             "bumps (depth incline)",
     .variants = {
         {"plain", "the same textured mesh and light without the bump map"},
         {"normals",
          "the bump map itself through the uvs (RGB from GetNormals; flat skin is (127, 127, 255))"}}});

}  // namespace

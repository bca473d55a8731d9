// ch19_tess_mesh.cpp — Tessellation of a Triangle Mesh (book section 19.7, figures 19-10 and 19-11)
// Keenan Crane's "Spot" cow (assets/meshes/spot) sent to the GPU as GL_PATCHES of 3 vertices, each
// vertex with its point, normal, uv and U and V axes (sec. 14.3, SetTangents). The vertex shader merely
// passes them on; the control shader sets the levels (and, in the cut variants, discards the near
// half's patches by giving them level 0, which opens the mesh); the evaluation shader (triangles,
// fractional_odd_spacing) blends the corners with gl_TessCoord's barycentric weights and displaces the
// point along the normal by the height map at its uv (sec. 19.1's displacement map); the pixel shader
// bump-maps (the bump map is GetNormals of the same height map) and texture-maps through the uvs, as
// figure 19-10, right. The height map is paired with the texture (kit/DepthFromTexture.h): the cow's
// patches, ears, eyes and hooves are high, its skin is 0, so the patches bulge out of the silhouette,
// which bump mapping alone cannot do. The evaluation shader also sees the whole triangle, so it decides
// there whether the triangle faces away from the eye and, if so, reverses the normal: back faces are
// lit in one pass, not the two passes (cull, flip, redraw) of the classic method.
// Seams stay closed: normals are averaged per position, and where a uv seam splits a point the two
// sides would read the height map at different uvs, so on an edge between two seam vertices the height
// is blended from the corners' heights, averaged per position (the book does not say how it keeps the
// whistle's seams shut).
// Differs from the book: Spot the cow, its height map derived from its texture, stands in for the whistle.
// Differs from the book: back faces' normals are reversed by the evaluation shader: one pass, not two.
// Differs from the book: facing is the normal against the direction to a corner, not cross(...).z < 0.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Mesh.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/PixelArrays.h"
#include "abinitio/Texture.h"
#include "kit/DepthFromTexture.h"
#include "kit/MeshScene.h"
#include "kit/TessScenes.h"

using namespace abinitio;

namespace {
const vec3 background(.95f, .95f, .93f), cowColor(.9f, .6f, .3f);
constexpr float kDisplacement = kit::tess_scenes::kMeshDisplacement, kIncline = .06f;
constexpr int textureUnit = 0, normalUnit = 1, heightUnit = 2;
const char *meshFile = "meshes/spot/spot_triangulated.obj", *textureFile = "meshes/spot/spot_texture.png";

const char *vShader = R"(#version 410 core
    in vec3 point, normal, uAxis, vAxis;
    in vec2 uv;
    in float seamHeight;
    out vec3 vPoint, vNormal, vUaxis, vVaxis;
    out vec2 vUv;
    out float vSeam;
    void main() {
        vPoint = point; vNormal = normal; vUaxis = uAxis; vVaxis = vAxis; vUv = uv; vSeam = seamHeight;
    })";

// One invocation per corner passes it on; the first sets the patch's levels (0 culls it).
const char *tcShader = R"(#version 410 core
    layout (vertices = 3) out;
    in vec3 vPoint[], vNormal[], vUaxis[], vVaxis[];
    in vec2 vUv[];
    in float vSeam[];
    out vec3 tcPoint[], tcNormal[], tcUaxis[], tcVaxis[];
    out vec2 tcUv[];
    out float tcSeam[];
    uniform float level = 4;
    uniform bool cut = false;
    void main() {
        tcPoint[gl_InvocationID] = vPoint[gl_InvocationID];
        tcNormal[gl_InvocationID] = vNormal[gl_InvocationID];
        tcUaxis[gl_InvocationID] = vUaxis[gl_InvocationID];
        tcVaxis[gl_InvocationID] = vVaxis[gl_InvocationID];
        tcUv[gl_InvocationID] = vUv[gl_InvocationID];
        tcSeam[gl_InvocationID] = vSeam[gl_InvocationID];
        if (gl_InvocationID == 0) {
            float x = (vPoint[0].x + vPoint[1].x + vPoint[2].x) / 3;
            float l = cut && x < 0 ? 0 : level;
            gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = l;
            gl_TessLevelInner[0] = l;
        }
    })";

// Sec. 19.7: location, normal, uv and local axes as weighted sums of the corners; the point displaced
// along the normal by the height map; then all into eye space. The triangle's facing, from its
// undisplaced eye-space corners, decides whether the normal is reversed. With perspective the test is
// the triangle's normal against the direction to a corner (the book's cross(...).z < 0 holds for an
// orthographic view).
const char *teShader = R"(#version 410 core
    layout (triangles, fractional_odd_spacing, ccw) in;
    in vec3 tcPoint[], tcNormal[], tcUaxis[], tcVaxis[];
    in vec2 tcUv[];
    in float tcSeam[];
    centroid out vec3 tePoint, teNormal;
    out vec3 teUaxis, teVaxis;
    out vec2 teUv;
    uniform mat4 modelview, persp;
    uniform sampler2D heightMap;
    uniform float displacement = .06;
    uniform bool reverseBackFaces = true;
    // The height map at t, except at a seam corner or on an edge between two seam corners (tcSeam >= 0:
    // their heights averaged per position), where both triangles along the seam must agree.
    float Height(vec2 t) {
        vec3 w = gl_TessCoord;
        for (int i = 0; i < 3; i++)
            if (w[i] == 1 && tcSeam[i] >= 0) return tcSeam[i];
        for (int i = 0; i < 3; i++) {
            int j = (i + 1) % 3, k = (i + 2) % 3;
            if (w[i] == 0 && tcSeam[j] >= 0 && tcSeam[k] >= 0) return w[j] * tcSeam[j] + w[k] * tcSeam[k];
        }
        return texture(heightMap, t).r;
    }
    void main() {
        vec2 t = vec2(0);
        vec3 p = vec3(0), n = vec3(0), ua = vec3(0), va = vec3(0);
        for (int i = 0; i < 3; i++) {
            float f = gl_TessCoord[i];
            p += f * tcPoint[i];
            n += f * tcNormal[i];
            t += f * tcUv[i];
            ua += f * tcUaxis[i];
            va += f * tcVaxis[i];
        }
        n = normalize(n);
        p += displacement * Height(t) * n;
        vec3 e0 = (modelview * vec4(tcPoint[0], 1)).xyz, e1 = (modelview * vec4(tcPoint[1], 1)).xyz,
             e2 = (modelview * vec4(tcPoint[2], 1)).xyz;
        bool backfacing = dot(cross(e1 - e0, e2 - e0), e0) > 0;
        if (backfacing && reverseBackFaces) n = -n;
        tePoint = (modelview * vec4(p, 1)).xyz;
        teNormal = (modelview * vec4(n, 0)).xyz;
        teUaxis = (modelview * vec4(ua, 0)).xyz;
        teVaxis = (modelview * vec4(va, 0)).xyz;
        teUv = t;
        gl_Position = persp * vec4(tePoint, 1);
    })";

// One-sided Phong (a normal turned away from the light gets ambient light only) of the texel, with the
// bump normal of sec. 14.4 when mapped; otherwise of the plain colour with the interpolated normal.
const char *pShader = R"(#version 410 core
    centroid in vec3 tePoint, teNormal;
    in vec3 teUaxis, teVaxis;
    in vec2 teUv;
    out vec4 pColor;
    uniform sampler2D textureMap, normalMap;
    uniform bool mapped = true;
    uniform vec3 color = vec3(.9, .6, .3), light = vec3(-1, 2, 3);
    // Red and green map to [-1, 1], blue to [0, 1] (GetNormals of sec. 14.1).
    vec3 BumpNormal() {
        vec4 bumpV = texture(normalMap, teUv);
        return normalize(vec3(2 * bumpV.r - 1, 2 * bumpV.g - 1, bumpV.b));
    }
    // Transforms vector b by the reference frame u, v, n.
    vec3 TransformToLocal(vec3 b, vec3 u, vec3 v, vec3 n) {
        return normalize(b.x * u + b.y * v + b.z * n);
    }
    void main() {
        vec3 N = normalize(teNormal), L = normalize(light - tePoint), E = normalize(-tePoint);
        if (mapped) N = TransformToLocal(BumpNormal(), normalize(teUaxis), normalize(teVaxis), N);
        vec3 c = mapped ? texture(textureMap, teUv).rgb : color;
        float d = max(0, dot(N, L)), s = dot(N, L) > 0 ? .3 * pow(max(0, dot(reflect(-L, N), E)), 30) : 0;
        pColor = vec4(min(vec3(1), (.1 + .85 * d) * c + s), 1);
    })";

// The height map's value at uv, bilinear between texel centres and repeating, as the GPU samples it.
float SampleHeight(const Image &map, vec2 uv) {
    float x = uv.x * map.width - .5f, y = uv.y * map.height - .5f;
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float fx = x - x0, fy = y - y0;
    auto at = [&](int i, int j) {
        return map.At((i % map.width + map.width) % map.width,
                      (j % map.height + map.height) % map.height)[0] /
               255.f;
    };
    return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
           fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

// Per vertex: -1, or, where a uv seam splits the point into several vertices, the mean height-map
// value over them, so that the evaluation shader displaces the seam alike from both sides.
std::vector<float> SeamHeights(const Mesh &mesh, const Image &heights) {
    std::vector<int> remap;
    int n = WeldPoints(mesh.points, remap);
    std::vector<float> sum(n, 0), seam(mesh.points.size(), -1);
    std::vector<int> count(n, 0);
    for (size_t i = 0; i < remap.size(); i++)
        sum[remap[i]] += SampleHeight(heights, mesh.uvs[i]), count[remap[i]]++;
    for (size_t i = 0; i < remap.size(); i++)
        if (count[remap[i]] > 1) seam[i] = sum[remap[i]] / count[remap[i]];
    return seam;
}

class TessMesh : public Demo {
public:
    bool Init() override {
        std::string error, file = FindAsset(meshFile), texPath = FindAsset(textureFile);
        if (file.empty() || texPath.empty())
            return Fail(std::string("cannot find ") + meshFile + " or its texture");
        if (!mesh.Read(file, &error)) return Fail(error);
        if (mesh.uvs.empty())
            return Fail(file + ": the mesh has no uvs for its height, bump and texture maps");
        Image texture;
        if (!ReadImage(texPath, texture, &error)) return Fail(error);
        program.Reset(LinkProgramViaCode(&vShader, &tcShader, &teShader, nullptr, &pShader));
        if (!program) return Fail("cannot build the tessellation shaders");
        Image heights = kit::DepthFromTexture(texture);
        MakeMaps(texture, heights);
        BufferVertices(SeamHeights(mesh, heights));
        VariantChanged();
        return true;
    }
    void VariantChanged() override {
        // the opened variants are undisplaced and plain, so only the lighting of the inside differs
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
        Bind(textureMap, textureUnit, "textureMap");
        Bind(normalMap, normalUnit, "normalMap");
        Bind(heightMap, heightUnit, "heightMap");
        bool open = VariantIs("open") || VariantIs("unlit-backs");
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "level", float(level));
        SetUniform(program, "cut", open);
        SetUniform(program, "mapped", !open);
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
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == '=' || key == Key::KeypadAdd) displacement = std::min(.2f, displacement + .01f);
        if (key == '-' || key == Key::KeypadSubtract) displacement = std::max(0.f, displacement - .01f);
        if (key == '[') level = std::max(1, level - 1);
        if (key == ']') level = std::min(16, level + 1);
        if (key == 'B') reverse = !reverse;
    }

private:
    Camera camera = kit::mesh_scene::StartCamera();  // the mesh demo's view
    Mesh mesh;  // reads and standardises the file; drawn here with the tessellation shaders
    Program program;
    VertexArray vao;
    Buffer vbo, ebo;
    Texture textureMap, normalMap, heightMap;
    int level = 4;
    float displacement = kDisplacement;
    bool reverse = true;

    // Binds texture t to its unit and names the unit to the sampler.
    void Bind(const Texture &t, int unit, const char *sampler) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, t);
        SetUniform(program, sampler, unit);
        glActiveTexture(GL_TEXTURE0);
    }
    // The colour, bump (GetNormals, sec. 15.6) and height maps, each on its own unit.
    void MakeMaps(const Image &texture, const Image &heights) {
        textureMap = LoadTexture(texture, textureUnit);
        heightMap = LoadTexture(heights, heightUnit, false);
        std::vector<unsigned char> depthPixels = kit::GreyTopRowFirst(heights);
        unsigned char *normalPixels =
            GetNormals(depthPixels.data(), heights.width, heights.height, 1, kIncline);
        normalMap = LoadTexture(normalPixels, heights.width, heights.height, 3, normalUnit);
        ForgetPixelArray(normalPixels);
        delete[] normalPixels;
    }
    // Points, normals, uvs, U and V axes (sec. 14.3) and seam heights in one buffer; triangles as the
    // patches' corners.
    void BufferVertices(const std::vector<float> &seamHeights) {
        std::vector<vec3> us, vs;
        SetTangents(mesh.points, mesh.uvs, mesh.triangles, us, vs);
        size_t n = mesh.points.size(), sizePts = n * sizeof(vec3), sizeUvs = n * sizeof(vec2);
        vao.Create();
        const void *parts[] = {mesh.points.data(), mesh.normals.data(), mesh.uvs.data(),
                               us.data(),          vs.data(),           seamHeights.data()};
        size_t sizes[] = {sizePts, sizePts, sizeUvs, sizePts, sizePts, n * sizeof(float)}, offsets[6], at = 0;
        std::vector<char> data(4 * sizePts + sizeUvs + n * sizeof(float));  // the arrays one after another
        for (int i = 0; i < 6; i++) {
            offsets[i] = at;
            std::memcpy(data.data() + at, parts[i], sizes[i]);
            at += sizes[i];
        }
        vbo.Create(GL_ARRAY_BUFFER, data.data(), data.size());
        ebo.Create(GL_ELEMENT_ARRAY_BUFFER, mesh.triangles.data(), mesh.triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, 0, offsets[0]);
        VertexAttribPointer(program, "normal", 3, 0, offsets[1]);
        VertexAttribPointer(program, "uv", 2, 0, offsets[2]);
        VertexAttribPointer(program, "uAxis", 3, 0, offsets[3]);
        VertexAttribPointer(program, "vAxis", 3, 0, offsets[4]);
        VertexAttribPointer(program, "seamHeight", 1, 0, offsets[5]);
        glBindVertexArray(0);
    }
};

ABINITIO_DEMO(
    TessMesh,
    {.id = "tess-mesh",
     .chapter = 19,
     .section = "19.7",
     .title = "Triangle mesh tessellated, displaced by a height map, bump- and texture-mapped, back "
              "faces lit in one pass",
     .keys = "drag: rotate; shift-drag: move; wheel: dolly; + / -: displacement; [ / ]: level; "
             "B: back-face reversal",
     .variants = {{"flat", "zero displacement (still bump- and texture-mapped): the plain mesh's silhouette"},
                  {"open", "the near half cut away: the inside (back faces) lit by the one-pass reversal"},
                  {"unlit-backs", "the same opening without the reversal: back faces dark"}}});

}  // namespace

// ch12_textured_triangle.cpp — Exercise: Textured Triangle (book sections 12.2 and 12.4, figures 12-2,
// 12-3 and 12-7)
// One triangle of three points and three uv texture coordinates, {0,0}, {0,1}, {1,1}: the upper-left
// triangular half of the image covers it. The vertex shader passes uv through, the rasterizer
// interpolates it, and the pixel shader looks the texel up (sampler2D textureImage on texture unit 0)
// and multiplies it by the shading intensity of sec. 9.2 (a light near the eye, so head on the
// texture shows at full strength). The image is a photo (assets/textures/chelsea.png; the book uses
// parrots); T switches to a numbered UV test image (assets/textures/uvtest.png) that shows which
// corner of the texture lands where.
// The bump variant is exercise 14.5, the bump-mapped triangle: this textured triangle with sec. 14.4's
// pixel shader, texture and bump together. The depth map of interest is the Earth's elevation
// (assets/textures/earth/srtm_ramp2...jpg, brighter is higher), made into a bump map by the book's
// GetNormals(filename), with its paired colour map as the texture; the triangle's U and V axes are
// sec. 14.2's M = P Invert(T). (A variant of this demo rather than of bump-quad, as the exercise
// applies ch. 14 to the textured triangle.)
// Differs from the book: the photo is assets/textures/chelsea.png, not the book's parrots.
// Keys and variants: see the registration below.
#include <string>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/PixelArrays.h"
#include "abinitio/Texture.h"
#include "kit/TexturedTriangleScene.h"

using namespace abinitio;

namespace {

// Sec. 12.4's vertex shader: transforms the point, passes uv through to be interpolated.
const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    in vec2 uv;
    out vec2 vuv;
    uniform mat4 modelview, persp;
    void main() {
        vuv = uv;
        gl_Position = persp * modelview * vec4(point, 1);
    }
)";

// The texel at the interpolated uv, times sec. 9.2's intensity (ambient + two-sided diffuse) for the
// triangle's one normal; the light lies near the eye, so head on the intensity is 1. When bumped
// (sec. 14.4), the normal is the bump map's, taken into the triangle's frame U, V, N, and lit one-sided.
const char *pixelShader = R"(
    #version 410 core
    in vec2 vuv;
    out vec4 pColor;
    uniform sampler2D textureImage, bumpMap;
    uniform mat4 modelview;
    uniform vec3 lightVec = vec3(.3, .3, 1);   // direction to the light, eye space
    uniform bool bumped = false;
    uniform vec3 uAxis, vAxis;                 // the triangle's frame, object space
    // Red and green map to [-1, 1], blue to [0, 1] (GetNormals of sec. 14.1).
    vec3 BumpNormal() {
        vec4 bumpV = texture(bumpMap, vuv);
        return normalize(vec3(2 * bumpV.r - 1, 2 * bumpV.g - 1, bumpV.b));
    }
    // Transforms vector b by the reference frame u, v, n.
    vec3 TransformToLocal(vec3 b, vec3 u, vec3 v, vec3 n) {
        return normalize(b.x * u + b.y * v + b.z * n);
    }
    void main() {
        vec3 N = normalize(mat3(modelview) * vec3(0, 0, 1)), L = normalize(lightVec);
        float intensity = clamp(.15 + abs(dot(N, L)), 0, 1);
        if (bumped) {
            vec3 u = normalize(mat3(modelview) * uAxis), v = normalize(mat3(modelview) * vAxis);
            vec3 n = TransformToLocal(BumpNormal(), u, v, N);
            intensity = clamp(.15 + max(0, dot(n, L)), 0, 1);
        }
        vec3 texColor = texture(textureImage, vuv).rgb;  // ignore alpha
        pColor = vec4(intensity * texColor, 1);          // make opaque
    }
)";

// The book's triangle and its uvs, and the variants' changes (figures 12-2 and 12-3): in
// kit/TexturedTriangleScene.h, with the first view.
using namespace abinitio::kit::textured_triangle_scene;
// The bump variant's maps (a paired depth and colour map), depth incline and light from the upper left.
const char *depthFile = "textures/earth/srtm_ramp2.world.5400x2700.jpg",
           *earthFile = "textures/earth/land_shallow_topo_2048.jpg";
constexpr float kDepthIncline = .15f;
const vec3 kRakingLight(-.6f, .6f, .55f);
constexpr int bumpUnit = 1;

// Sec. 14.2: the affine M with p = M (t, 1) for the triangle's three points and uvs takes the texture
// axes into object space, the triangle's local u and v axes.
void TriangleAxes(const vec3 *p, const vec2 *t, vec3 &uAxis, vec3 &vAxis) {
    mat3 P = Transpose(mat3(p[0], p[1], p[2]));
    mat3 T = Transpose(mat3(vec3(t[0], 1), vec3(t[1], 1), vec3(t[2], 1)));
    mat3 M = P * Invert(T);
    uAxis = normalize(M * vec3(1, 0, 0));
    vAxis = normalize(M * vec3(0, 1, 0));
}

class TexturedTriangle : public Demo {
public:
    // Builds the program, reads both images onto texture unit 0 and fills the vertex buffer.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::string why;
        // LoadTexture falls back to the default checkerboard if a file is missing; say so in the title.
        photo = LoadTexture(FindAsset("textures/chelsea.png"), textureUnit, true, &why);
        if (!why.empty()) status = why;
        uvTest = LoadTexture(FindAsset("textures/uvtest.png"), textureUnit, true, &why);
        if (!why.empty()) status = why;
        VariantChanged();
        return true;
    }
    // Each variant has its own points or uvs: one buffer, points then uvs (sec. 12.4 InitVertexBuffer);
    // the bump variant reads its maps the first time it is shown.
    void VariantChanged() override {
        std::string why;
        if (VariantIs("bump") && !earth && !ReadBumpMaps(why)) status = why;
        const vec3 *points = VariantIs("changed-shape") ? kMovedPoints : kBookPoints;
        const vec2 *uvs = VariantIs("changed-uvs") ? kChangedUvs : kBookUvs;
        size_t sizePts = sizeof(kBookPoints), sizeUvs = sizeof(kBookUvs);
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, nullptr, sizePts + sizeUvs);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sizePts), points);
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sizePts), GLsizeiptr(sizeUvs), uvs);
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "uv", 2, 0, sizePts);
        glBindVertexArray(0);
        TriangleAxes(points, uvs, uAxis, vAxis);
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // Binds the chosen texture to its unit, tells the shader the unit, and draws the triangle.
    void Display(double) override {
        glClearColor(.18f, .2f, .24f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        glActiveTexture(GL_TEXTURE0 + textureUnit);
        bool bump = VariantIs("bump") && earth;
        glBindTexture(GL_TEXTURE_2D, bump ? earth : showUvTest ? uvTest : photo);
        SetUniform(program, "textureImage", textureUnit);
        glActiveTexture(GL_TEXTURE0 + bumpUnit);
        glBindTexture(GL_TEXTURE_2D, bumpMap);
        SetUniform(program, "bumpMap", bumpUnit);
        glActiveTexture(GL_TEXTURE0);
        SetUniform(program, "bumped", bump && bumpOn);
        SetUniform(program, "lightVec", bump ? kRakingLight : vec3(.3f, .3f, 1));
        SetUniform(program, "uAxis", uAxis);
        SetUniform(program, "vAxis", vAxis);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        vao.Bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'T') showUvTest = !showUvTest;
        if (key == 'N') bumpOn = !bumpOn;
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices;
    int textureUnit = 0;  // the GPU texture unit, chosen by the application
    Texture photo, uvTest, earth, bumpMap;
    bool showUvTest = false, bumpOn = true;
    vec3 uAxis, vAxis;  // the triangle's local frame (sec. 14.2)

    // The bump variant's colour map and, from the depth map by GetNormals (sec. 14.1), its bump map;
    // false with why naming the file that cannot be read. Read when the bump variant is first shown.
    bool ReadBumpMaps(std::string &why) {
        std::string depth = FindAsset(depthFile), colour = FindAsset(earthFile);
        if (depth.empty() || colour.empty())
            return why = std::string("cannot find ") + depthFile + " or " + earthFile, false;
        if (!ReadTexture(colour, earth, textureUnit, true, &why)) return false;
        int w = 0, h = 0;
        unsigned char *normalPixels = GetNormals(depth.c_str(), &w, &h, kDepthIncline);
        if (!normalPixels) return why = depth + ": cannot be read as a depth map", false;
        bumpMap = LoadTexture(normalPixels, w, h, 3, bumpUnit);
        ForgetPixelArray(normalPixels);
        delete[] normalPixels;
        return true;
    }
    // Head on, the triangle (x -.4..6, y -.5..8) centred in the view.
    Camera camera = StartCamera();
};

ABINITIO_DEMO(TexturedTriangle,
              {.id = "textured-triangle",
               .chapter = 12,
               .section = "12.4",
               .title = "A textured triangle: uv coordinates select the part of the image",
               .keys = "T: photo / numbered UV test image; N: bump map on / off (bump); drag: rotate; "
                       "shift-drag or right-drag: move; wheel: dolly",
               .variants = {
                   {"changed-uvs", "figure 12-2: uvs {0,1}, {1,1}, {1,0} show the other half, turned"},
                   {"changed-shape", "figure 12-3: the top corner moved; the texture stretches with it"},
                   {"bump", "exercise 14.5: texture and bump map together (the Earth and its elevation)"}}});

}  // namespace

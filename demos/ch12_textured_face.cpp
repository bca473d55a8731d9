// ch12_textured_face.cpp — Exercise: Texture-Mapped Face (book section 12.5, figure 12-10; one-sided
// texture from sec. 12.4)
// The smooth-shaded face of exercise 10.2 (demos/data/face.txt reflected about x = 0, unit size) with
// texture coordinates made from the points' x, y: uv = .5 (1 + x, 1 + y), so the +/-1 square of the
// face covers the 0-1 square of the image. The vertex shader transforms uv by the uniform
// textureTransform = Translate(dx, dy, 0) * Scale(sx, sy, 1), which aligns the image with the mesh; the
// pixel shader lights the texel with Phong shading (sec. 10.1). The picture is a portrait (Eileen
// Collins, assets/textures/astronaut.png), and the transform's defaults are what put its eyes on the
// mesh's eyes and its mouth on the mesh's mouth: they are solved from those three features, measured
// in the photo, and the mesh's eye and mouth vertices. T switches to the numbered UV test image, shown
// with the identity transform (so the raw uvs show), and U turns lighting off so only the texel shows.
// Differs from the book: textureTransform scales x and y apart (with one s the mouth lands on the upper lip).
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Embedded.h"
#include "abinitio/GLObjects.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/Texture.h"
#include "kit/SmoothFaceScene.h"

using namespace abinitio;

namespace {

// Sec. 12.5 STEP 3: points and normals to eye space, and uv through textureTransform.
const char *vertexShader = R"(
    #version 410 core
    in vec3 point, normal;
    in vec2 uv;
    centroid out vec3 vPoint, vNormal;
    out vec2 vuv;
    uniform mat4 modelview, persp;
    uniform mat4 textureTransform = mat4(1);
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;
        vuv = (textureTransform * vec4(uv, 0, 1)).xy;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";

// Phong lighting (sec. 10.1) of the texel, or of the plain colour on the back when oneSided.
const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 vPoint, vNormal;
    in vec2 vuv;
    out vec4 pColor;
    uniform sampler2D textureImage;
    uniform vec3 lightPos = vec3(-2, 2, -1);       // local light, eye space, upper left in front
    uniform vec3 defaultColor = vec3(.92, .68, .55);
    uniform bool oneSided = false, lit = true;
    uniform float a = .25, kd = .8, ks = .3, k = 60;
    void main() {
        vec3 N = normalize(vNormal);
        vec3 E = normalize(vPoint);                // eye (at the origin) to the point
        bool front = dot(N, E) < 0;                // the normal faces the eye
        if (!front) N = -N;                        // light the side that is seen
        vec3 texColor = texture(textureImage, vuv).rgb;
        vec3 color = oneSided && !front ? defaultColor : texColor;
        if (!lit) { pColor = vec4(color, 1); return; }
        vec3 L = normalize(lightPos - vPoint);
        vec3 R = reflect(L, N);
        float d = kd * max(0, dot(N, L));
        float s = ks * pow(max(0, dot(R, E)), k);
        pColor = vec4(clamp((a + d) * color + s * vec3(1), 0, 1), 1);
    }
)";

// The photo's features, measured in pixels of the 512 x 512 image (top row 0): pupil centres and the
// middle of the mouth between the lips (only its height is used: the face is symmetric about x = 0).
const vec2 photoLeftEye(203.3f, 99.5f), photoRightEye(246.8f, 101.6f), photoMouth(224.5f, 143.5f);
constexpr int photoSize = 512;
// The half face's vertices at the centre of its eye and on its mouth line (face.txt: 51 eye_c, 11 mouth);
// ReflectHalf keeps them at these indices.
constexpr int eyeVertex = 51, mouthVertex = 11;

// The uv of pixel p of the photo (v up, as textures are read).
vec2 PhotoUv(vec2 p) { return vec2((p.x + .5f) / photoSize, 1 - (p.y + .5f) / photoSize); }

// A texture transform Translate(dx, dy, 0) * Scale(sx, sy, 1).
struct TextureTransform {
    float dx = 0, dy = 0, sx = 1, sy = 1;
    mat4 Matrix() const { return Translate(dx, dy, 0) * Scale(sx, sy, 1); }
};

// The transform that takes the mesh's uvs of its eyes (eye, mirrored at 1 - eye.x) and mouth to the
// photo's eyes and mouth: sx from the eyes' separation, sy from the eyes-to-mouth height, then the
// translation that puts the eyes' midpoint on the photo's.
TextureTransform AlignToPhoto(vec2 eye, vec2 mouth) {
    vec2 left = PhotoUv(photoLeftEye), right = PhotoUv(photoRightEye), photoMid = (left + right) * .5f;
    vec2 meshMid(.5f, eye.y);
    TextureTransform t;
    t.sx = (right.x - left.x) / (2 * eye.x - 1);
    t.sy = (photoMid.y - PhotoUv(photoMouth).y) / (eye.y - mouth.y);
    t.dx = photoMid.x - t.sx * meshMid.x;
    t.dy = photoMid.y - t.sy * meshMid.y;
    return t;
}

class TexturedFace : public Demo {
public:
    // Builds the program, the face mesh with its uvs, and both textures (unit 0).
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::string why;
        if (!BuildMesh(why)) return Fail(why);
        photo = LoadTexture(FindAsset("textures/astronaut.png"), 0, true, &why);
        if (!why.empty()) status = why;  // the default checkerboard is shown instead
        uvTest = LoadTexture(FindAsset("textures/uvtest.png"), 0, true, &why);
        if (!why.empty()) status = why;
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // Sends the texture transform (sec. 12.5 STEP 3) and draws the face.
    void Display(double) override {
        glClearColor(.18f, .2f, .24f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, showUvTest ? uvTest : photo);
        SetUniform(program, "textureImage", 0);
        SetUniform(program, "textureTransform", Current().Matrix());
        SetUniform(program, "modelview", back ? camera.modelview * RotateY(180) : camera.modelview);
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "oneSided", VariantIs("one-sided"));
        SetUniform(program, "lit", lit);
        vao.Bind();
        glDrawElements(GL_TRIANGLES, GLsizei(3 * nTriangles), GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    // Alignment of the image shown (X, Y, S, V; shift the other way), R reset, T image, U lighting,
    // B back.
    void Key(int key, int mods) override {
        TextureTransform &t = Current();
        float sign = mods & ModShift ? -1.f : 1.f, factor = mods & ModShift ? 1 / 1.1f : 1.1f;
        if (key == 'X') t.dx += sign * .05f;
        if (key == 'Y') t.dy += sign * .05f;
        if (key == 'S') t.sx *= factor, t.sy *= factor;
        if (key == 'V') t.sy *= factor;
        if (key == 'R') t = showUvTest ? TextureTransform() : photoAligned;
        if (key == 'T') showUvTest = !showUvTest;
        if (key == 'U') lit = !lit;
        if (key == 'B') back = !back;
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices, elements;
    size_t nTriangles = 0;
    Texture photo, uvTest;
    // The texture transforms (sec. 12.5): the photo's starts aligned, the UV test image's as the identity.
    TextureTransform photoAligned, photoTransform, uvTestTransform;
    bool showUvTest = false, lit = true, back = false;
    // As smooth-face (kit/SmoothFaceScene.h): 5 units away, turned 20 degrees about y.
    Camera camera = kit::smooth_face_scene::StartCamera();

    // The transform of the image shown, which the keys change.
    TextureTransform &Current() { return showUvTest ? uvTestTransform : photoTransform; }
    // Reads and reflects the half face, sizes it to +/-1, and uploads points, normals and
    // uvs = .5 (1 + x, 1 + y) (sec. 12.5 STEP 2). On failure, why says what is wrong.
    bool BuildMesh(std::string &why) {
        const char *text = EmbeddedText("face.txt");
        if (!text) {
            why = "face.txt is not embedded in this build";
            return false;
        }
        std::vector<vec3> points, normals;
        std::vector<int3> triangles;
        std::vector<int2> creases;
        if (!ReadFaceData(text, points, triangles, creases, &why)) {
            why = "face.txt " + why;
            return false;
        }
        ReflectHalf(points, triangles, 0, 1e-3f);
        SetUnitSize(points);
        SetVertexNormals(points, triangles, normals);
        // The front is the side facing +z (toward the viewer at the start), whatever the winding.
        vec3 sum(0, 0, 0);
        for (vec3 n : normals) sum = sum + n;
        if (sum.z < 0)
            for (vec3 &n : normals) n = -n;
        std::vector<vec2> uvs;
        for (vec3 p : points) uvs.push_back(vec2(1 + p.x, 1 + p.y) * .5f);
        if (uvs.size() <= size_t(eyeVertex)) {
            why = "face.txt has no eye vertex " + std::to_string(eyeVertex);
            return false;
        }
        photoTransform = photoAligned = AlignToPhoto(uvs[eyeVertex], uvs[mouthVertex]);
        size_t sizePts = points.size() * sizeof(vec3), sizeUvs = uvs.size() * sizeof(vec2);
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, nullptr, 2 * sizePts + sizeUvs);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sizePts), points.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sizePts), GLsizeiptr(sizePts), normals.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(2 * sizePts), GLsizeiptr(sizeUvs), uvs.data());
        elements.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "normal", 3, 0, sizePts);
        VertexAttribPointer(program, "uv", 2, 0, 2 * sizePts);
        glBindVertexArray(0);
        nTriangles = triangles.size();
        return true;
    }
};

ABINITIO_DEMO(TexturedFace,
              {.id = "textured-face",
               .chapter = 12,
               .section = "12.5",
               .title = "A texture-mapped face: uvs from x, y and a textureTransform that aligns the photo",
               .keys = "X/shift-X, Y/shift-Y: move the texture; S/shift-S: scale it, V/shift-V: its height "
                       "(vertical scale); "
                       "R: reset; T: photo / UV test image; U: lighting on/off; B: turn the face around; "
                       "drag: rotate; shift-drag: move; wheel: dolly",
               .variants = {{"one-sided", "texture on the front only; the back is plain (sec. 12.4)"}}});

}  // namespace

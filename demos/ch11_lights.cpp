// ch11_lights.cpp — Exercise: Lights! Action! (book section 11.5, with the widgets of sec 11.1-11.4)
// The smooth, Phong-shaded face of exercise 10.2 (kit/Face.h; lit per pixel, two-sided) lit by a
// local light at lightSource = (1.7, 1.1, 1.3), as the exercise defines it. The light is drawn as a
// red Disk at its 3-D position (Draw.h under camera.fullview). A mouse-down on the disk (MouseOver,
// sec 11.1) picks the light and the Mover (sec 11.2) drags it in the plane through it perpendicular
// to the view; a mouse-down anywhere else goes to the Camera. The picked light stays selected (a
// ring marks it) so the wheel moves it along the line of sight (toward the eye, or away with a
// negative spin); with no light selected the wheel dollies the camera.
// ArrowV (sec 11.3) draws 3-D, depth-tested lines with a 2-D-looking head at the face's vertices; the
// Magnifier (sec 11.4) starts on the face's lit cheek edge and enlarges its window as squares in the
// lower left. The lit varyings are `centroid`: with multisampling a pixel half off a triangle would
// otherwise evaluate its normal outside it, and along a silhouette the two-sided test lights such pixels;
// the sphere variant, whose whole outline is such a fold, is the probe of it.
// Differs from the book: the bonus's diffuse term is tinted by each light's colour, to show where each falls.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Magnifier.h"
#include "abinitio/Widgets.h"
#include "kit/Face.h"
#include "kit/LightsScene.h"

using namespace abinitio;
using namespace abinitio::kit::lights_scene;  // the lights' places, StartCamera

namespace {

// Transforms point and normal into eye space for the pixel shader (as in exercise 10.2).
const char *vertexShader = R"(
    #version 410 core
    in vec3 point, normal;
    centroid out vec3 vPoint, vNormal;
    uniform mat4 modelview, persp;
    void main() {
        vPoint = (modelview * vec4(point, 1)).xyz;
        vNormal = (modelview * vec4(normal, 0)).xyz;
        gl_Position = persp * vec4(vPoint, 1);
    }
)";

// The bonus's multi-light pixel shader: diffuse summed over the lights, specular highlights
// accumulated in each light's colour, and a light counts only when it is on the viewer's side of the
// surface. Unlike the book's listing, the diffuse term is tinted by the light's colour too, so each
// coloured light shows where it falls, not just in its highlight (white lights give the book's result).
const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 vPoint, vNormal;
    out vec4 pColor;
    uniform int nLights;
    uniform vec3 lights[8];        // eye space
    uniform vec3 lightColors[8];
    uniform vec3 color;            // the surface's diffuse colour
    uniform float a = .15, ks = .7, k = 50;
    void main() {
        vec3 N = normalize(vNormal);
        vec3 E = -normalize(vPoint);   // point to eye (at the origin)
        bool sideViewer = dot(E, N) < 0;
        vec3 diffuse = vec3(0), specular = vec3(0);
        for (int i = 0; i < nLights; i++) {
            vec3 L = normalize(lights[i] - vPoint);
            bool sideLight = dot(L, N) < 0;
            if (sideLight == sideViewer) {
                diffuse += abs(dot(N, L)) * lightColors[i];
                vec3 R = reflect(-L, N);    // the highlight direction
                float h = max(0, dot(R, E));
                specular += ks * pow(h, k) * lightColors[i];
            }
        }
        pColor = vec4(clamp((a + diffuse) * color + specular, 0, 1), 1);
    }
)";

// A light: a world-space position the Mover can drag, and its colour.
struct Light {
    vec3 p, color;
};

const vec3 kDiskColor(1, 0, 0);
// The bonus's coloured lights: red, green and blue at their places.
const Light kColoredLights[] = {{kColoredLightPlaces[0], {1, 0, 0}},
                                {kColoredLightPlaces[1], {0, 1, 0}},
                                {kColoredLightPlaces[2], {0, 0, 1}}};

constexpr float kFaceScale = 1.3f;  // the face spans +/-1.3, clear of the lights
constexpr int kArrowEvery = 2;      // every other vertex gets a normal arrow
constexpr float kDiskSize = 12;     // pixels, as in the book's Disk(lightSource, 12, ...)

// The sphere variant's sphere, clear of the lights as the face is: its pole points at the eye of the
// start view, and its rings of 64 points are spaced so that one is exactly its outline from there (where
// the normal is square to the eye: cos phi = r / d, d the eye's distance). So no visible triangle has a
// corner turned from the eye, and a normal can face away from it only where it is evaluated outside its
// triangle: on the outline, in the pixels it half covers, unless the lit varyings are centroid.
void OutlinedSphere(std::vector<vec3> &points, std::vector<vec3> &normals, std::vector<int3> &triangles) {
    const float radius = 1.2f;
    const int slices = 64, inner = 24, outer = 12;  // rings from the pole to the outline, and beyond
    vec4 centre = StartCamera().modelview * vec4(0, 0, 0, 1);
    float outline = std::acos(radius / length(vec3(centre.x, centre.y, centre.z)));
    points.clear(), normals.clear(), triangles.clear();
    for (int i = 0; i <= inner + outer; i++) {
        float phi = i <= inner ? outline * i / inner : outline + (Pi - outline) * (i - inner) / outer;
        for (int j = 0; j <= slices; j++) {
            float theta = 2 * Pi * j / slices;
            vec3 n(std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi));
            normals.push_back(n);
            points.push_back(radius * n);
        }
    }
    for (int i = 0; i < inner + outer; i++)
        for (int j = 0; j < slices; j++) {
            int a = i * (slices + 1) + j, b = a + slices + 1;  // b: the next ring, away from the eye
            triangles.push_back(int3(a, b, b + 1));
            triangles.push_back(int3(a, b + 1, a + 1));
        }
}

class Lights : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::string why;
        if (!BuildSurface(why)) return Fail(why);
        VariantChanged();
        return true;
    }
    // Each variant starts from its own lights, an unmoved view and no selection.
    void VariantChanged() override {
        std::string why;
        if (!BuildSurface(why)) status = why;
        lights.clear();
        if (VariantIs("colored"))
            lights.assign(std::begin(kColoredLights), std::end(kColoredLights));
        else
            lights.push_back({kLightSource, vec3(1, 1, 1)});
        mover.Unset();
        picked = nullptr;
        showMagnifier = VariantIs("magnifier");
    }
    // The camera's aspect and arcball, and the magnifier sized to about a third of the window.
    void Resize(int width, int height) override {
        camera.Resize(width, height);
        int side = MagnifierSide(width, height);
        magnifier.blockSize = kMagnifierBlock;
        magnifier.displaySize = int2(side, side);
        // On the face's lit right cheek edge, where the silhouette's stair steps show: the face spans
        // +/-1.3 wide 9 units away, about .17 of the height right of the centre.
        magnifier.srcLoc = int2(width / 2 + int(.17f * height), height / 2);
    }
    void Display(double) override {
        glClearColor(.18f, .2f, .24f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        SetUniform(program, "modelview", camera.modelview);
        SetUniform(program, "persp", camera.persp);
        // The lights go to the pixel shader in eye space (transformed by the modelview, sec 11.5).
        std::vector<vec3> eyeLights, colors;
        for (const Light &l : lights) {
            vec4 h = camera.modelview * vec4(l.p, 1);
            eyeLights.push_back(vec3(h.x, h.y, h.z));
            colors.push_back(l.color);
        }
        int n = int(lights.size());
        SetUniform(program, "nLights", n);
        SetUniform3v(program, "lights", n, &eyeLights[0].x);
        SetUniform3v(program, "lightColors", n, &colors[0].x);
        SetUniform(program, "color", n > 1 ? vec3(.9f, .9f, .9f) : vec3(.92f, .68f, .55f));  // 10.2's skin
        vao.Bind();
        glDrawElements(GL_TRIANGLES, GLsizei(3 * nTriangles), GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        UseDrawShader(camera.fullview, Width(), Height());
        if (VariantIs("normals")) DrawNormals();
        // Each light as a disk at its 3-D position (depth-tested: the face can hide it); a ring
        // marks the selected one, which the wheel moves.
        for (const Light &l : lights) {
            Disk(l.p, kDiskSize, n > 1 ? l.color : kDiskColor);
            if (mover.IsSet(&l.p)) Disk(l.p, kDiskSize + 10, vec3(1, 1, 1), 1, true);
        }
        if (showMagnifier) {
            glDisable(GL_DEPTH_TEST);
            magnifier.Display(int2(10, 10), Width(), Height());
        }
    }
    // Picks, in order: a light's disk (the Mover drags it), the magnifier's source window, the camera.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (!down) {
            if (picked == &camera) camera.MouseUp();
            mover.Up();
            picked = nullptr;
            return;
        }
        picked = nullptr;
        for (Light &l : lights)
            if (MouseOver(x, y, l.p, camera.fullview, Width(), Height())) {
                picked = &l.p;
                mover.Down(&l.p, x, y, camera.modelview, camera.persp, Width(), Height());
                return;
            }
        mover.Unset();  // a click off the lights deselects them
        if (showMagnifier && magnifier.Hit(x, y)) {
            picked = &magnifier;
            magnifier.Down(x, y);
            return;
        }
        picked = &camera;
        CameraButton(camera, x, y, button, down, mods);
    }
    // Drags whatever the mouse-down picked.
    void MouseMove(float x, float y, int mods) override {
        if (picked == &camera) CameraMove(camera, x, y, mods);
        if (picked == &magnifier) magnifier.Drag(x, y);
        if (picked && picked != &camera && picked != &magnifier)
            mover.Drag(x, y, camera.modelview, camera.persp, Width(), Height());
    }
    // The wheel moves a selected light along the view (Mover::Wheel); otherwise it dollies the camera.
    void MouseWheel(float spin, int mods) override { MoverOrCameraWheel(mover, camera, spin, mods); }
    void Key(int key, int) override {
        if (key == 'M') showMagnifier = !showMagnifier;
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices, elements;
    std::vector<vec3> points, normals;  // the face's vertices and their unit normals
    size_t nTriangles = 0;
    bool showsSphere = false;  // which surface is buffered
    std::vector<Light> lights;
    Mover mover;             // repositions the picked light
    void *picked = nullptr;  // &light.p, &camera, &magnifier or nullptr (as the book's `picked`)
    bool showMagnifier = false;
    Magnifier magnifier;
    // Head on, 9 units away, so the book's light at (1.7, 1.1, 1.3) is in view (at 5 it would be
    // outside a 30-degree view); the face spans most of the window's height.
    Camera camera = StartCamera();

    // Buffers the variant's surface unless it is the one buffered: the face of 10.2, or (sphere) a
    // smooth sphere, whose whole outline is a fold where the surface turns away from the eye.
    bool BuildSurface(std::string &why) {
        bool sphere = VariantIs("sphere");
        if (nTriangles && sphere == showsSphere) return true;
        std::vector<int3> triangles;
        if (sphere)
            OutlinedSphere(points, normals, triangles);
        else if (!kit::SmoothFace(points, normals, triangles, why, kFaceScale))
            return false;
        // One buffer: the points, then the normals (sec 10.2's layout).
        size_t sizePts = points.size() * sizeof(vec3);
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, nullptr, 2 * sizePts);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sizePts), points.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sizePts), GLsizeiptr(sizePts), normals.data());
        elements.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "normal", 3, 0, sizePts);
        glBindVertexArray(0);
        nTriangles = triangles.size();
        showsSphere = sphere;
        return true;
    }
    // Sec 11.3: a normal arrow (ArrowV) at every kArrowEvery-th vertex, depth-tested so arrows
    // behind the face are hidden.
    void DrawNormals() {
        // heads and lines shrink in small windows (as the 128-pixel golden image) so arrows stay apart
        float head = std::clamp(Height() / 50.f, 3.f, 8.f), lineWidth = Height() < 256 ? 1.f : 1.5f;
        for (size_t k = 0; k < points.size(); k += kArrowEvery)
            ArrowV(points[k], .3f * normals[k], camera.modelview, camera.persp, vec3(1, .85f, .1f), lineWidth,
                   head);
    }
};

ABINITIO_DEMO(
    Lights,
    {.id = "lights",
     .chapter = 11,
     .section = "11.5",
     .title = "Lights! Action!: dragging lights with the Mover",
     .keys = "drag a light's disk: move it in the view plane; wheel: move the selected "
             "light along the view (else dolly); drag elsewhere: rotate, shift-drag or "
             "right-drag: move; M: magnifier (drag its source window)",
     .variants = {
         {"colored", "bonus \"Multiple Lights\": red, green and blue lights, each draggable, summed"},
         {"normals", "sec 11.3: surface normals drawn as arrows (ArrowV) at the vertices"},
         {"magnifier", "sec 11.4: the Magnifier shows enlarged pixels; drag its yellow source outline"},
         {"sphere",
          "a smooth sphere in place of the face: its dark outline shows no lit specks (centroid)"}}});

}  // namespace

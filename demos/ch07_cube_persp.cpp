// ch07_cube_persp.cpp — Exercise: Cube in Perspective (book section 7.6, figures 7-11 and 7-12)
// A colourful cube (one colour per corner) seen through Perspective(fieldOfView, aspect, near, far):
// the left half of the window shows it solid, the right half the same cube outlined face by face
// with lines 5 pixels wide (fig. 7-11). Each half is its own glViewport of w/2 x h, and the aspect
// ratio comes from that half, so the cube keeps its shape whatever the window's size (sec. 7.5).
// It starts turned by RotateY(-30)*RotateX(15) so three faces show; a drag of (+100, +50) pixels
// brings it back to face the eye squarely.
// S stretches the cube along its z axis (bonus 1). The wheel dollies as the book's code does:
// forward (spin > 0) pushes the cube away, back brings it nearer.
// Differs from the book: no glLineWidth(5) in the core profile, so each face's loop is Draw.h's Lines.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>

#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "kit/Cube.h"
#include "kit/CubePerspScene.h"

using namespace abinitio;
using namespace abinitio::kit;
using namespace abinitio::kit::cube_persp_scene;  // the starting view and drag rate

namespace {

const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    in vec3 color;
    out vec3 vColor;
    uniform mat4 view;                 // persp*modelview: one matrix for all transformations
    void main() {
        gl_Position = view*vec4(point, 1);
        vColor = color;
    }
)";

const char *pixelShader = R"(
    #version 410 core
    in vec3 vColor;
    out vec4 pColor;
    void main() {
        pColor = vec4(vColor, 1);
    }
)";

class CubePersp : public Demo {
public:
    // Builds the program and one buffer of points then colours, with the triangles as indices.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        vao.Create();
        vertexBuffer.Create(GL_ARRAY_BUFFER, nullptr, sizeof(cube::points) + sizeof(cube::colors));
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(cube::points), cube::points);
        glBufferSubData(GL_ARRAY_BUFFER, sizeof(cube::points), sizeof(cube::colors), cube::colors);
        // Core profile: glDrawElements reads indices from a bound element buffer, not client memory.
        indexBuffer.Create(GL_ELEMENT_ARRAY_BUFFER, cube::triangles, sizeof(cube::triangles));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "color", 3, 0, sizeof(cube::points));
        return true;
    }

    // Solid cube in the left viewport, outlined cube in the right, both with the same view.
    void Display(double) override {
        glClearColor(.45f, .5f, .55f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        int halfWidth = std::max(1, Width() / 2);  // a 1-pixel-wide window still has a viewport
        float aspectRatio = float(halfWidth) / float(Height());
        mat4 persp = Perspective(fieldOfView, aspectRatio, nearDist, farDist);
        mat4 scale = Scale(cubeSize, cubeSize, cubeStretch);  // unit cube too big; z stretch
        mat4 rot = RotateY(rotNew.x) * RotateX(rotNew.y);     // mouse-specified
        mat4 modelview = Translate(tranNew) * rot * scale;    // all affine transformations
        glUseProgram(program);
        SetUniform(program, "view", persp * modelview);
        vao.Bind();
        glViewport(0, 0, halfWidth, Height());  // left half: solid cube
        glDrawElements(GL_TRIANGLES, 3 * cube::nTriangles, GL_UNSIGNED_INT, nullptr);
        glViewport(halfWidth, 0, halfWidth, Height());  // right half: line-drawn cube
        // The book's glLineWidth(5) and one GL_LINE_LOOP per face, as 5-pixel thick lines.
        UseDrawShader(persp * modelview, halfWidth, Height());
        for (int i = 0; i < cube::nFaces; i++)  // draw outline each face
            for (int k = 0; k < 4; k++) {
                int a = cube::faces[i][k], b = cube::faces[i][(k + 1) % 4];
                Line(cube::points[a], cube::points[b], lineWidth, cube::colors[a], cube::colors[b]);
            }
        glViewport(0, 0, Width(), Height());
    }

    // Press remembers where the drag starts; release keeps the rotation and translation reached.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (button != MouseLeft) return;
        dragging = down;
        if (down) {
            mouseDown = vec2(x, y);
            // Move the cube with the cursor: world units per pixel at the cube's distance.
            tranSpeed = 2 * std::abs(tranNew.z) * std::tan(Radians(fieldOfView / 2)) / float(Height());
        } else {
            rotOld = rotNew;
            tranOld = tranNew;
        }
    }

    // Drag rotates about Y (horizontal motion) and X (vertical); shift-drag translates (sec. 6.6).
    void MouseMove(float x, float y, int mods) override {
        if (!dragging) return;
        vec2 dif = vec2(x, y) - mouseDown;  // y is up here, the opposite of the book's GLFW cursor
        if (mods & ModShift)
            tranNew = tranOld + tranSpeed * vec3(dif.x, dif.y, 0);
        else
            rotNew = rotOld + rotSpeed * vec2(dif.x, -dif.y);
    }

    // Dolly, the book's way: wheel forward (spin > 0) moves the cube away down -z, back brings it
    // nearer, so that it can be pulled through the near clipping plane.
    void MouseWheel(float spin, int mods) override {
        tranNew.z += spin > 0 ? -.1f : .1f;  // dolly in/out
        tranOld.z = tranNew.z;
    }

    // F / shift-F: field of view; S / shift-S: z stretch (bonus 1, with the book's limits).
    void Key(int key, int mods) override {
        bool shift = mods & ModShift;
        if (key == 'F') {
            fieldOfView += shift ? -5 : 5;
            fieldOfView = fieldOfView < 5 ? 5 : fieldOfView > 150 ? 150 : fieldOfView;
        }
        if (key == 'S') {
            cubeStretch *= shift ? .9f : 1.1f;
            cubeStretch = cubeStretch < .02f ? .02f : cubeStretch;
        }
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertexBuffer, indexBuffer;
    float fieldOfView = kFieldOfView, cubeSize = kCubeSize, cubeStretch = cubeSize;
    float lineWidth = 5;                                       // pixels, the book's glLineWidth(5)
    float nearDist = .001f, farDist = 500;                     // distances along the -z axis
    vec2 mouseDown, rotOld = kStartRotation, rotNew = rotOld;  // .x about the Y axis, .y about X, in degrees
    vec3 tranOld = kStartTranslation, tranNew = tranOld;
    float rotSpeed = kRotSpeed, tranSpeed = .001f;  // degrees and world units per pixel dragged
    bool dragging = false;
};

ABINITIO_DEMO(CubePersp,
              {.id = "cube-persp",
               .chapter = 7,
               .section = "7.6",
               .title = "Cube in perspective: solid and outlined",
               .keys = "drag: rotate; shift-drag: move; wheel: dolly; F / shift-F: wider / narrower "
                       "field of view (5 to 150 degrees); S / shift-S: stretch / unstretch in z"});

}  // namespace

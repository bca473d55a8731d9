// ch08_cube_camera.cpp — Exercise: the perspective cube through the Camera class (book section 8.3)
// The picture of exercise 7.6 — a colourful cube solid in the left viewport and outlined face by
// face with 5-pixel lines in the right (Draw.h's thick Lines, as in cube-persp) — but the mouse
// now works through Camera (sec. 8.2): a drag turns the cube with the arcball and keeps the
// horizon level, shift-drag moves it, the wheel dollies. The camera is given the half-window size
// (the book's Camera(winWidth/2, winHeight, ...)), so its aspect ratio and arcball fit one
// viewport; a drag in either half works the same.
// It starts with the rotation (15, -30, 0) of cube-persp's starting view, so the two match.
// Differs from the book: no glLineWidth(5) in the core profile, so each face's loop is Draw.h's thick Lines.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>

#include "abinitio/Camera.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "kit/Cube.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    in vec3 color;
    out vec3 vColor;
    uniform mat4 view;                 // camera.fullview*Scale(...): one matrix for all transformations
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

class CubeCamera : public Demo {
public:
    // Builds the program and one buffer of points then colours, with the triangles as indices.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        vao.Create();
        vertexBuffer.Create(GL_ARRAY_BUFFER, nullptr, sizeof(cube::points) + sizeof(cube::colors));
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(cube::points), cube::points);
        glBufferSubData(GL_ARRAY_BUFFER, sizeof(cube::points), sizeof(cube::colors), cube::colors);
        indexBuffer.Create(GL_ELEMENT_ARRAY_BUFFER, cube::triangles, sizeof(cube::triangles));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        VertexAttribPointer(program, "color", 3, 0, sizeof(cube::points));
        return true;
    }

    // The camera sees one viewport: half the window's width.
    void Resize(int width, int height) override { camera.Resize(std::max(1, width / 2), height); }

    // Solid cube in the left viewport, outlined cube in the right, both through the camera.
    void Display(double) override {
        glClearColor(.45f, .5f, .55f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        int halfWidth = std::max(1, Width() / 2);  // a 1-pixel-wide window still has a viewport
        glUseProgram(program);
        // The camera has no scale of its own: the cube's size and stretch come after it.
        mat4 view = camera.fullview * Scale(cubeSize, cubeSize, cubeStretch);
        SetUniform(program, "view", view);
        vao.Bind();
        glViewport(0, 0, halfWidth, Height());  // left half: solid cube
        glDrawElements(GL_TRIANGLES, 3 * cube::nTriangles, GL_UNSIGNED_INT, nullptr);
        glViewport(halfWidth, 0, halfWidth, Height());  // right half: line-drawn cube
        // Exercise 7.6's glLineWidth(5) outline of each face, as thick lines (none in the core profile).
        UseDrawShader(view, halfWidth, Height());
        for (int i = 0; i < cube::nFaces; i++)
            for (int k = 0; k < 4; k++) {
                int a = cube::faces[i][k], b = cube::faces[i][(k + 1) % 4];
                Line(cube::points[a], cube::points[b], lineWidth, cube::colors[a], cube::colors[b]);
            }
        glViewport(0, 0, Width(), Height());
    }

    // Press starts a camera drag in the viewport under the cursor; release ends it.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (button != MouseLeft) return;
        if (down) {
            // Sec. 7.5: with several viewports, mouse-down finds the one holding the cursor; the
            // camera then gets coordinates relative to it for the whole drag.
            xOffset = x >= Width() / 2 ? float(Width() / 2) : 0;
            // Translation follows the cursor: world units per pixel at the cube's distance.
            camera.SetSpeed(2 * std::abs(camera.GetTran().z) * std::tan(Radians(camera.GetFOV() / 2)) /
                            float(Height()));
            camera.MouseDown(x - xOffset, y, mods & ModShift, mods & ModControl);
        } else
            camera.MouseUp();
    }

    // Drag rotates (arcball, level horizon); shift-drag translates.
    void MouseMove(float x, float y, int mods) override {
        if (camera.down) camera.MouseDrag(x - xOffset, y, mods & ModShift);
    }

    // Dolly (shift: roll about the view axis).
    void MouseWheel(float spin, int mods) override { camera.MouseWheel(spin, mods & ModShift); }

    // F / shift-F: field of view; S / shift-S: z stretch (the book's limits).
    void Key(int key, int mods) override {
        bool shift = mods & ModShift;
        if (key == 'F') {
            float fov = camera.GetFOV() + (shift ? -5 : 5);
            camera.SetFOV(fov < 5 ? 5 : fov > 150 ? 150 : fov);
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
    float cubeSize = .05f, cubeStretch = cubeSize, lineWidth = 5;  // lineWidth in pixels
    // Sized properly by Resize before the first frame; initial turn, then 1 unit down -z, 30 degrees.
    Camera camera{250, 500, vec3(15, -30, 0), vec3(0, 0, -1), 30};
    float xOffset = 0;  // left edge of the viewport the current drag started in
};

ABINITIO_DEMO(CubeCamera,
              {.id = "cube-camera",
               .chapter = 8,
               .section = "8.3",
               .title = "Perspective cube through the Camera class",
               .keys = "drag: rotate (arcball, level horizon); shift-drag: move; wheel: dolly; "
                       "shift-wheel: roll; F / shift-F: wider / narrower field of view (5 to 150 degrees); "
                       "S / shift-S: stretch / unstretch in z"});

}  // namespace

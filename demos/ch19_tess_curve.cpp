// ch19_tess_curve.cpp — Tessellation of a Bézier Curve (book section 19.4)
// The cubic Bézier of chapter 16, but drawn by the GPU: one patch of four vertices, tessellated as
// `isolines` (outer levels {1, res}: one line of res segments), and the evaluation shader computes
// each point from gl_TessCoord.s and the four control points, given as the uniform pts[4] as in the
// book. The control polygon is drawn in grey and the control points as red disks, which the mouse
// drags (MouseOver and the Mover, sec. 11.1-11.2) in the plane facing the view. The title bar shows
// res and the segments GL_PRIMITIVES_GENERATED counted.
// Keys and variants: see the registration below.
#include <algorithm>
#include <string>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/Draw.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Widgets.h"
#include "kit/TessScenes.h"

using namespace abinitio;

namespace {

// A no-op vertex shader: the evaluation shader makes every vertex.
const char *vertexShader = R"(
    #version 410 core
    void main() {
        gl_Position = vec4(0);
    }
)";

// Sec 19.4's evaluation shader: the Bernstein form of the cubic at t = gl_TessCoord.s.
const char *tessEvalShader = R"(
    #version 410 core
    layout (isolines, equal_spacing) in;
    uniform vec3 pts[4];
    uniform mat4 view;
    void main() {
        float t = gl_TessCoord.s, t2 = t*t, t3 = t*t2;
        float T = 1-t, T2 = T*T, T3 = T*T2;
        vec3 p = T3*pts[0]+3*t*T2*pts[1]+3*t2*T*pts[2]+t3*pts[3];
        gl_Position = view*vec4(p, 1);
    }
)";

// The curve's one colour.
const char *pixelShader = R"(
    #version 410 core
    out vec4 pColor;
    uniform vec3 color = vec3(0, .2, .9);
    void main() {
        pColor = vec4(color, 1);
    }
)";

constexpr int kDefaultRes = 24;  // segments: the polyline's corners just show at full size
constexpr int kMaxRes = 64;      // GL_MAX_TESS_GEN_LEVEL is at least 64
constexpr float kDiskSize = 14;  // control points' disks, pixels
const vec3 (&kPoints)[4] = kit::tess_scenes::kCurvePoints;  // the start curve

class TessCurve : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, &tessEvalShader, nullptr, &pixelShader));
        if (!program) return Fail("cannot build the tessellation program");
        vao.Create();  // core profile draws need a vertex array, even with no attributes
        glBindVertexArray(0);
        query.Create();
        std::copy(std::begin(kPoints), std::end(kPoints), pts);
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    void Display(double) override {
        glClearColor(.95f, .95f, .92f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);  // a curve and its control points: nothing to hide
        glUseProgram(program);
        SetUniform(program, "view", camera.fullview);
        SetUniform3v(program, "pts", 4, &pts[0].x);
        // Sec 19.4: outer level 0 is the number of lines (1), outer level 1 the segments in each.
        float inner[] = {float(res), float(res)}, outer[] = {1, float(res), 1, 1};
        glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, outer);
        glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, inner);
        glPatchParameteri(GL_PATCH_VERTICES, 4);
        vao.Bind();
        glBeginQuery(GL_PRIMITIVES_GENERATED, query);
        glDrawArrays(GL_PATCHES, 0, 4);
        glEndQuery(GL_PRIMITIVES_GENERATED);
        glBindVertexArray(0);
        GLuint segments = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &segments);
        status = "res " + std::to_string(res) + ": " + std::to_string(segments) + " segments";
        // The control polygon, then the points (a ring marks the one being dragged).
        UseDrawShader(camera.fullview, Width(), Height());
        for (int i = 0; i < 3; i++) Line(pts[i], pts[i + 1], 1.5f, vec3(.6f, .6f, .6f), .8f);
        for (vec3 &p : pts) {
            Disk(p, kDiskSize, vec3(.85f, .1f, .1f));
            if (mover.IsSet(&p)) Disk(p, kDiskSize + 8, vec3(.85f, .1f, .1f), 1, true);
        }
    }
    // A control point under the mouse goes to the Mover, otherwise the camera takes the drag.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        vec3 *picked = nullptr;
        for (vec3 &p : pts)
            if (down && !picked && MouseOver(x, y, p, camera.fullview, Width(), Height())) picked = &p;
        MoverOrCameraButton(mover, camera, picked, x, y, button, down, mods, Width(), Height());
    }
    void MouseMove(float x, float y, int mods) override {
        MoverOrCameraMove(mover, camera, x, y, mods, Width(), Height());
    }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }
    // The resolution keys: - and =, shift halves or doubles.
    void Key(int key, int mods) override {
        bool shift = mods & ModShift;
        if (key == '-') res = shift ? res / 2 : res - 1;
        if (key == '=') res = shift ? res * 2 : res + 1;
        res = std::clamp(res, 1, kMaxRes);
    }

private:
    Program program;
    VertexArray vao;
    Query query;  // GL_PRIMITIVES_GENERATED around the curve's draw
    vec3 pts[4];  // the control points, world space
    int res = kDefaultRes;
    Mover mover;
    // Head on, 6 units away: the curve spans about two thirds of the width.
    Camera camera = kit::tess_scenes::CurveCamera();
};

ABINITIO_DEMO(TessCurve,
              {.id = "tess-curve",
               .chapter = 19,
               .section = "19.4",
               .title = "Tessellation of a Bezier curve with isolines",
               .keys = "- / =: segments down / up (shift: halve / double; 1..64); drag a control point: "
                       "move it; elsewhere drag: rotate, shift-drag or right-drag: move; wheel: "
                       "dolly"});

}  // namespace

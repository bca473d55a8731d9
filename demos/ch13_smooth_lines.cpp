// ch13_smooth_lines.cpp — Coverage Blending: Smooth Lines (book section 13.3, exercise 13.8 B)
// The wire cube of chapter 7 drawn with one-pixel GL_LINES, aliased at left; at right
// coverage-blended (GL_LINE_SMOOTH with GL_BLEND and SRC_ALPHA, ONE_MINUS_SRC_ALPHA, multisampling
// off), or super-sampled instead (key S). Each half is rendered into its own RenderTarget and copied
// to the screen pixel for pixel (kit/AntialiasHalves.h); below each half a Magnifier (sec 11.4)
// shows the same window of the cube's front bottom edge enlarged.
// Differs from the book: each half is drawn into an offscreen RenderTarget, so one window shows both at once.
// Keys and variants: see the registration below.
#include <cmath>
#include <vector>

#include "kit/AntialiasHalves.h"
#include "kit/Cube.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// The wire cube: one colour; alpha 1, which GL_LINE_SMOOTH multiplies by the pixel's coverage.
const char *lineVertexShader = R"(
    #version 410 core
    in vec3 point;
    uniform mat4 view;
    void main() { gl_Position = view * vec4(point, 1); }
)";
const char *linePixelShader = R"(
    #version 410 core
    uniform vec3 color;
    out vec4 pColor;
    void main() { pColor = vec4(color, 1); }
)";

const vec3 kLineColor(1, 1, 1);

class SmoothLines : public AntialiasHalves {
public:
    // Starts with coverage-blended lines at right.
    void VariantChanged() override {
        rightMultisampled = false;
        AntialiasHalves::VariantChanged();
    }
    void Key(int key, int mods) override {
        AntialiasHalves::Key(key, mods);
        if (key == 'S') rightMultisampled = !rightMultisampled;
    }

private:
    Program lineProgram;
    VertexArray cubeVao;
    Buffer cubeBuffer, cubeElements;
    int nCubeEdges = 0;
    bool rightMultisampled = false;  // S: the right half super-sampled instead of smooth lines

    // The cube's 12 edges (each face's four, every edge shared by two faces kept once).
    bool InitPicture() override {
        lineProgram.Reset(LinkProgramViaCode(&lineVertexShader, &linePixelShader));
        if (!lineProgram) return false;
        std::vector<int2> edges;
        for (const int4 &f : cube::faces)
            for (int k = 0; k < 4; k++) {
                int a = f[k], b = f[(k + 1) % 4];
                bool seen = false;
                for (int2 e : edges) seen = seen || (e.i1 == b && e.i2 == a) || (e.i1 == a && e.i2 == b);
                if (!seen) edges.push_back(int2(a, b));
            }
        nCubeEdges = int(edges.size());
        cubeVao.Create();
        cubeBuffer.Create(GL_ARRAY_BUFFER, cube::points, sizeof(cube::points));
        cubeElements.Create(GL_ELEMENT_ARRAY_BUFFER, edges.data(), edges.size() * sizeof(int2));
        VertexAttribPointer(lineProgram, "point", 3, 0, size_t(0));
        glBindVertexArray(0);
        return true;
    }
    // The cube turned to show three faces, in perspective, in a half's upper part.
    mat4 CubeView() const {
        vec2 c;
        float s;
        PicturePlace(c, s);
        float w = float(HalfWidth()), h = float(HalfHeight());
        // a square picture of the cube (aspect 1), placed where the letter of ch13_supersample.cpp
        // would be: in clip space, scaled to 2.2 letter units across and moved to its centre
        float side = 2.2f * s;
        mat4 place = Translate(2 * c.x / w - 1, 2 * c.y / h - 1, 0) * Scale(side / w, side / h, 1);
        mat4 modelview = Translate(0, 0, -6) * RotateX(20) * RotateY(-30 + turn);
        return place * Perspective(30, 1, .1f, 20) * modelview;
    }
    // A point on the cube's front bottom edge (y = -1, z = 1), slanted in the picture.
    int2 MagnifierStart() const override {
        vec4 a = CubeView() * vec4(-.3f, -1, 1, 1);
        vec2 p((a.x / a.w + 1) * HalfWidth() / 2, (a.y / a.w + 1) * HalfHeight() / 2);
        return int2(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    // One-pixel lines; at right coverage-blended (sec 13.3) unless super-sampled instead.
    void DrawPicture(bool right) override {
        bool smoothLines = right && !rightMultisampled;
        if (smoothLines) {
            glDisable(GL_MULTISAMPLE);  // else multisample overrides blend
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glEnable(GL_LINE_SMOOTH);
        }
        glUseProgram(lineProgram);
        SetUniform(lineProgram, "view", CubeView());
        SetUniform(lineProgram, "color", kLineColor);
        cubeVao.Bind();
        glDrawElements(GL_LINES, 2 * nCubeEdges, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glDisable(GL_LINE_SMOOTH);
        glDisable(GL_BLEND);
        glEnable(GL_MULTISAMPLE);
    }
    const char *LeftLabel() const override { return "aliased lines"; }
    const char *RightLabel() const override { return rightMultisampled ? nullptr : "GL_LINE_SMOOTH + blend"; }
};

ABINITIO_DEMO(SmoothLines,
              {.id = "smooth-lines",
               .chapter = 13,
               .section = "13.3",
               .title = "Smooth lines: aliased (left) vs coverage-blended GL_LINE_SMOOTH lines (right)",
               .keys = "S: smooth lines or super-sampling at right; 1/2/4/8: sub-pixels requested "
                       "(clamped to GL_MAX_SAMPLES); M: magnifiers; drag a magnifier's source window; "
                       "wheel: turn the cube"});

}  // namespace

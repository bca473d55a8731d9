// ch02_chessboard.cpp — Exercise: Chessboard (book section 2.4)
// Eight rows and columns of alternating black and white squares, computed in the pixel shader
// from gl_FragCoord (no loop); the squares scale with the window. The square at the lower left
// is black: row and column both even (or both odd) give black.
// Keys and variants: see the registration below.
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"

using namespace abinitio;

namespace {

// The corners come from gl_VertexID, so no vertex buffer is needed (sec. 3.2 does the same).
const char *vertexShader = R"(
    #version 410 core
    const vec2 pts[4] = vec2[4](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(1, -1));
    void main() {
        gl_Position = vec4(pts[gl_VertexID], 0, 1);
    }
)";

const char *pixelShader = R"(
    #version 410 core
    uniform float windowWidth, windowHeight;
    uniform int mode = 0;              // 0 chessboard, 1 checker, 2 circles, 3 gradient
    out vec4 pColor;
    bool Odd(int i) { return i % 2 == 1; }
    void main() {
        vec2 squareSize = vec2(windowWidth, windowHeight) / 8;
        int col = int(gl_FragCoord.x / squareSize.x), row = int(gl_FragCoord.y / squareSize.y);
        bool black = Odd(row) == Odd(col);
        vec3 white = mode == 1 && row >= 4 ? vec3(1, 0, 0) : vec3(1);
        if (mode == 2) {               // rings one square wide about the centre
            vec2 d = (gl_FragCoord.xy - vec2(windowWidth, windowHeight) / 2) / squareSize;
            black = Odd(int(length(d)));
        }
        pColor = vec4(black ? vec3(0) : white, 1);
        if (mode == 3) {               // x+y runs from 0 to w+h: divide to bring it into [0,1]
            float t = (gl_FragCoord.x + gl_FragCoord.y) / (windowWidth + windowHeight);
            pColor = vec4(t, 0.25, 1 - t, 1);
        }
    }
)";

class Chessboard : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        vao.Create();
        return true;
    }
    void Display(double) override {
        int mode = VariantIs("checker") ? 1 : VariantIs("circles") ? 2 : VariantIs("gradient") ? 3 : 0;
        glUseProgram(program);
        SetUniform(program, "windowWidth", float(Width()));
        SetUniform(program, "windowHeight", float(Height()));
        SetUniform(program, "mode", mode);
        vao.Bind();
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    }

private:
    Program program;
    VertexArray vao;
};

ABINITIO_DEMO(Chessboard, {.id = "chessboard",
                           .chapter = 2,
                           .section = "2.4",
                           .title = "Chessboard from gl_FragCoord",
                           .variants = {{"checker", "bonus 1: upper half black and red"},
                                        {"circles", "bonus 2: a circular pattern of concentric rings"},
                                        {"gradient", "bonus 3: colour from x+y mapped into [0,1]"}}});

}  // namespace

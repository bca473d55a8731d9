// ch02_clear.cpp — Clearing the Screen, version 2 (book section 2.3)
// The shader version: a vertex buffer of four corners, a vertex shader that passes them on and
// a pixel shader that colours every pixel green. Core profile has no GL_QUADS, so the square is
// a triangle fan.
// Keys and variants: see the registration below.
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"

using namespace abinitio;

namespace {

const char *vertexShader = R"(
    #version 410 core
    in vec2 point;                        // 2D point from GPU memory
    void main() {
        gl_Position = vec4(point, 0, 1);  // transform vertex (here: none)
    }
)";

const char *pixelShader = R"(
    #version 410 core
    out vec4 pColor;
    void main() {
        pColor = vec4(0, 1, 0, 1);        // r, g, b, alpha: green
    }
)";

class Clear : public Demo {
public:
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        float pts[][2] = {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}};  // the square 'object'
        vao.Create();
        vBuffer.Create(GL_ARRAY_BUFFER, pts, sizeof(pts));
        VertexAttribPointer(program, "point", 2, 0, (void *)0);
        return true;
    }
    void Display(double) override {
        glUseProgram(program);
        vao.Bind();
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);  // the whole window
        glFlush();
    }

private:
    Program program;
    VertexArray vao;
    Buffer vBuffer;
};

ABINITIO_DEMO(Clear,
              {.id = "clear", .chapter = 2, .section = "2.3", .title = "Clearing the screen with shaders"});

}  // namespace

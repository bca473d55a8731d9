// ch02_clear.cpp — Clearing the Screen, version 2 (book section 2.3)
// The shader version: a vertex buffer of four corners, a vertex shader that passes them on and
// a pixel shader that colours every pixel green. The book's calls are all here: LinkProgramViaCode,
// glGenBuffers/glBindBuffer/glBufferData, VertexAttribPointer and glDrawArrays, in Init and Display.
// Differs from the book: no GL_QUADS in the core profile, so a GL_TRIANGLE_FAN; a vertex array is bound too.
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
        // The core profile draws only with a vertex array bound (the book's #version 130 needs none).
        GLuint id;
        glGenVertexArrays(1, &id);
        vao.Reset(id);  // deleted with the demo
        glBindVertexArray(vao);
        // Sec. 2.3's InitVertexBuffer: create a GPU buffer, make it active, copy the 4 vertices.
        glGenBuffers(1, &id);  // ID for GPU buffer
        vBuffer.Reset(id);
        glBindBuffer(GL_ARRAY_BUFFER, vBuffer);  // make it active
        glBufferData(GL_ARRAY_BUFFER, sizeof(pts), pts, GL_STATIC_DRAW);
        return true;
    }
    void Display(double) override {
        glUseProgram(program);  // set local shader
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vBuffer);                  // activate vertex buffer
        VertexAttribPointer(program, "point", 2, 0, (void *)0);  // set vertex feeder
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);                     // the whole window
        glFlush();                                               // complete all GL ops
    }

private:
    Program program;
    VertexArray vao;
    Buffer vBuffer;
};

ABINITIO_DEMO(Clear,
              {.id = "clear", .chapter = 2, .section = "2.3", .title = "Clearing the screen with shaders"});

}  // namespace

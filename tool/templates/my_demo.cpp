// @FILE@: the demo '@ID@' — a colourful triangle (book sec. 4.3) as an abinitio::Demo; the app
// (window or headless) owns the loop and calls Init once, Resize on a new size, Display every frame.
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"

using namespace abinitio;

namespace {

const vec2 points[] = {{-.45f, -.45f}, {.1f, .45f}, {.75f, 0}};
const vec3 colors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

const char *vertexShader = R"(
    #version 410 core
    in vec2 point;
    in vec3 color;
    out vec4 vColor;
    void main() {
        gl_Position = vec4(point, 0, 1);
        vColor = vec4(color, 1);
    }
)";

const char *pixelShader = R"(
    #version 410 core
    in vec4 vColor;
    out vec4 pColor;
    void main() {
        pColor = vColor;
    }
)";

}  // namespace

class MyDemo : public Demo {
public:
    // Builds the shader program and one buffer with the points followed by the colours.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        vao.Create();  // the core profile draws only with a vertex array bound
        vertices.Create(GL_ARRAY_BUFFER, nullptr, sizeof(points) + sizeof(colors));
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(points), points);
        glBufferSubData(GL_ARRAY_BUFFER, sizeof(points), sizeof(colors), colors);
        VertexAttribPointer(program, "point", 2, 0, size_t(0));
        VertexAttribPointer(program, "color", 3, 0, sizeof(points));
        return true;
    }
    // Clears to dark grey and draws the triangle.
    void Display(double time) override {
        glClearColor(.2f, .2f, .2f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        vao.Bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    // A key pressed in the window (GLFW key codes); see also MouseButton, MouseMove, MouseWheel.
    void Key(int key, int mods) override {}

private:
    Program program;
    VertexArray vao;
    Buffer vertices;
};

ABINITIO_DEMO(MyDemo, {.id = "@ID@", .chapter = 1, .section = "1", .title = "My first demo", .keys = ""});

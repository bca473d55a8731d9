// ch04_triangle.cpp — A Colorful Triangle (book section 4.3, figure 4-3)
// One triangle, (-.45,-.45) red, (.1,.45) green, (.75,0) blue, on white: the rasterizer
// interpolates the vertex colours across the interior (sec 4.2), so the centre is a mix of all three.
// Points and colours lie in one vertex buffer as adjacent arrays (figure 4-6).
// Keys and variants: see the registration below.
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
        pColor = vColor;               // the colour the rasterizer interpolated
    }
)";

class ColorfulTriangle : public Demo {
public:
    // Builds the program and one buffer holding the points followed by the colours.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, nullptr, sizeof(points) + sizeof(colors));
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(points), points);
        glBufferSubData(GL_ARRAY_BUFFER, sizeof(points), sizeof(colors), colors);
        // The colours start where the points end: that offset is the attribute's pointer.
        VertexAttribPointer(program, "point", 2, 0, size_t(0));
        VertexAttribPointer(program, "color", 3, 0, sizeof(points));
        return true;
    }
    // Clears to white and draws the three vertices as one triangle.
    void Display(double) override {
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        vao.Bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices;
};

ABINITIO_DEMO(
    ColorfulTriangle,
    {.id = "triangle", .chapter = 4, .section = "4.3", .title = "A colorful triangle", .variants = {}});

}  // namespace

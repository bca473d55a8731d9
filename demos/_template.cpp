// chNN_name.cpp — Section title as the book prints it (book section N.N, figure N-N)
// What the picture shows, in the book's words: a colourful triangle on white (as in sec. 4.3) that a
// drag moves; the template every demo starts from.
// Differs from the book: (only if it does) what and why, e.g. "core profile: no GL_QUADS".
// Keys and variants: see the registration below.
//
// To add a demo: copy this file to demos/chNN_name.cpp, rename the class, fill in the header above
// and the registration below, and write its PROBE_TEST in tests/gl/ (README: "Writing a demo").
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
    uniform vec2 offset;
    out vec3 vColor;
    void main() {
        gl_Position = vec4(point + offset, 0, 1);
        vColor = color;
    }
)";

const char *pixelShader = R"(
    #version 410 core
    in vec3 vColor;
    uniform bool grey;
    out vec4 pColor;
    void main() {
        float g = dot(vColor, vec3(.3, .59, .11));
        pColor = vec4(grey ? vec3(g) : vColor, 1);
    }
)";

class Template : public Demo {
public:
    // Builds shaders and buffers once; Fail("why") if the demo cannot run here.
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
    // The framebuffer has a new size (in pixels, never zero); keep what depends on it.
    void Resize(int width, int height) override {}
    // Draws one frame; time is seconds since the demo started (register .animates if it matters).
    void Display(double time) override {
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        SetUniform(program, "offset", offset);
        SetUniform(program, "grey", VariantIs("grey"));
        vao.Bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    // A button went down or up at (x, y): framebuffer pixels from the lower left.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        dragging = down && button == MouseLeft;
        last = vec2(x, y);
    }
    // The cursor moved: a left drag moves the triangle with it.
    void MouseMove(float x, float y, int mods) override {
        if (!dragging) return;
        offset += (vec2(x, y) - last) * 2 / vec2(float(Width()), float(Height()));  // pixels to clip units
        last = vec2(x, y);
    }
    // The wheel turned by spin notches (positive away from the user).
    void MouseWheel(float spin, int mods) override {}
    // A key was pressed: R puts the triangle back (the app keeps Tab, H, PageUp/PageDown, F12, Esc).
    void Key(int key, int mods) override {
        if (key == 'R') offset = vec2(0, 0);
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices;
    vec2 offset{0, 0}, last{0, 0};
    bool dragging = false;
};

ABINITIO_DEMO(Template, {.id = "template",
                         .chapter = 4,
                         .section = "4.3",
                         .title = "A new demo: a triangle that a drag moves",
                         .keys = "drag: move the triangle; R: put it back",
                         .variants = {{"grey", "the same triangle in shades of grey"}}});

}  // namespace

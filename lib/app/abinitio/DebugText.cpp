#include "abinitio/DebugText.h"

#include "abinitio/ContextResources.h"

// stb_easy_font is header-only and static: the functions this file does not call would warn.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include <vector>

namespace abinitio {

namespace {

const char *vertexShader = R"(
    #version 410 core
    in vec2 point;                       // stb_easy_font pixels: origin top left, y down
    uniform vec2 origin, viewport;
    uniform float scale;
    void main() {
        vec2 p = origin + scale * vec2(point.x, -point.y);
        gl_Position = vec4(2 * p / viewport - 1, 0, 1);
    }
)";

const char *pixelShader = R"(
    #version 410 core
    uniform vec3 color;
    out vec4 pColor;
    void main() { pColor = vec4(color, 1); }
)";

// stb_easy_font's vertex: position and an unused colour.
struct EasyVertex {
    float x, y, z;
    unsigned char rgba[4];
};

}  // namespace

bool DebugText::Build() {
    program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
    if (!program) return false;
    vao.Create();
    vbo.Create();
    ebo.Create();
    return true;
}

void DebugText::Draw(const std::string &text, float x, float y, int width, int height, float scale,
                     vec3 color) {
    if (text.empty() || width <= 0 || height <= 0) return;
    if (!program && !Build()) return;
    // About 270 bytes of vertices per character is stb_easy_font's documented worst case.
    std::vector<char> buffer(text.size() * 300 + 1024);
    int quads = stb_easy_font_print(0, 0, const_cast<char *>(text.c_str()), nullptr, buffer.data(),
                                    int(buffer.size()));
    if (quads <= 0) return;
    // Quads become two triangles each: core profile has no GL_QUADS.
    std::vector<GLuint> indices;
    indices.reserve(size_t(quads) * 6);
    for (GLuint q = 0; q < GLuint(quads); q++)
        for (GLuint i : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(4 * q + i);
    vao.Bind();
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(quads) * 4 * sizeof(EasyVertex), buffer.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLuint)), indices.data(),
                 GL_STREAM_DRAW);
    VertexAttribPointer(program, "point", 2, sizeof(EasyVertex), (void *)0);
    glUseProgram(program);
    SetUniform(program, "origin", vec2(x, y));
    SetUniform(program, "viewport", vec2(float(width), float(height)));
    SetUniform(program, "scale", scale);
    SetUniform(program, "color", color);
    GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_TEST);
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
    if (depth) glEnable(GL_DEPTH_TEST);
    glBindVertexArray(0);
}

void DebugText::DrawOverlay(const std::string &help, const std::string &status, int width, int height) {
    float scale = width >= 1000 ? 2 : width >= 600 ? 1.5f : 1;
    auto draw = [&](const std::string &text, float y, vec3 color) {
        Draw(text, 9, y - 1, width, height, scale, vec3(0, 0, 0));
        Draw(text, 8, y, width, height, scale, color);
    };
    BindDefaultFramebuffer();
    glViewport(0, 0, width, height);
    if (!help.empty()) draw(help, height - 8, vec3(1, 1, .6f));
    if (!status.empty()) draw(status, 8 + LineHeight(scale), vec3(1, .4f, .3f));
}

}  // namespace abinitio

// ch04_letter.cpp — Exercise: A Colorful Letter (book sections 4.4-4.5, figure 4-4)
// A capital F of 10 vertices and 8 triangles (demos/kit/Letter.h), each vertex its own colour,
// made unit size by SetUnitSize and drawn on white with glDrawElements from an element buffer.
// Triangle edges meet only at vertices, so the interpolated colours have no seams.
// Differs from the book: the indices are in an element buffer (the core profile's way), not a client array.
// Keys and variants: see the registration below.
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "kit/Letter.h"
#include "kit/LetterScenes.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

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

// A uniform chooses per draw call between the interpolated colour and one flat shade (bonus 2).
const char *pixelShader = R"(
    #version 410 core
    in vec4 vColor;
    out vec4 pColor;
    uniform bool flatShade = false;
    uniform vec3 flatColor = vec3(.35);
    void main() {
        pColor = flatShade ? vec4(flatColor, 1) : vColor;
    }
)";

// Bonus 1: a whole vertex in sequence (figure 4-7).
struct Vertex {
    vec2 point;
    vec3 color;
};

class ColorfulLetter : public Demo {
public:
    // Builds the program and two vertex arrays over the same element buffer: one whose buffer
    // holds adjacent point and colour arrays (figure 4-6), one with interleaved vertices.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::vector<vec2> points = letter::UnitPoints(letter_scenes::kLetterUnitSize);
        size_t sPoints = points.size() * sizeof(vec2), sColors = sizeof(letter::colors);
        // Adjacent arrays: colours start where the points end.
        contiguousVao.Create();
        contiguous.Create(GL_ARRAY_BUFFER, nullptr, sPoints + sColors);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sPoints), points.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sPoints), GLsizeiptr(sColors), letter::colors);
        VertexAttribPointer(program, "point", 2, 0, size_t(0));
        VertexAttribPointer(program, "color", 3, 0, sPoints);
        // The element buffer is part of the VAO's state, so each VAO binds it.
        elements.Create(GL_ELEMENT_ARRAY_BUFFER, letter::triangles, sizeof(letter::triangles));
        // Interleaved: the stride is one Vertex, and the colour sits one vec2 into it.
        std::vector<Vertex> vertices;
        for (int i = 0; i < letter::nPoints; i++) vertices.push_back({points[i], letter::colors[i]});
        interleavedVao.Create();
        interleaved.Create(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(Vertex));
        VertexAttribPointer(program, "point", 2, sizeof(Vertex), size_t(0));
        VertexAttribPointer(program, "color", 3, sizeof(Vertex), sizeof(vec2));
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
        return true;
    }
    // Clears to white and draws all triangles at once, or (alternate) one triangle per call.
    void Display(double) override {
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        (VariantIs("interleaved") ? interleavedVao : contiguousVao).Bind();
        if (VariantIs("alternate")) {
            for (int i = 0; i < letter::nTriangles; i++) {
                SetUniform(program, "flatShade", i % 2 == 0);
                glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, reinterpret_cast<void *>(i * sizeof(int3)));
            }
        } else {
            SetUniform(program, "flatShade", false);
            glDrawElements(GL_TRIANGLES, 3 * letter::nTriangles, GL_UNSIGNED_INT, nullptr);
        }
    }

private:
    Program program;
    VertexArray contiguousVao, interleavedVao;
    Buffer contiguous, interleaved, elements;
};

ABINITIO_DEMO(ColorfulLetter,
              {.id = "letter",
               .chapter = 4,
               .section = "4.5",
               .title = "A colorful letter",
               .variants = {
                   {"interleaved", "bonus 1: one array of struct Vertex {point, color}: the same picture"},
                   {"alternate",
                    "bonus 2: triangles drawn one at a time, the even ones flat grey, the odd colourful"}}});

}  // namespace

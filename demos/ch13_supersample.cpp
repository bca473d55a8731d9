// ch13_supersample.cpp — Super-Sampling (book section 13.2, exercise 13.8 A)
// The colourful letter of exercise 4.5, turned 20 degrees so its edges are slanted, drawn twice: the
// left half of the window single-sampled (every pixel is letter or background, so its edges
// staircase), the right half super-sampled (multisampled) with the requested 1, 2, 4 or 8
// sub-pixels, clamped to GL_MAX_SAMPLES (the clamp is printed: llvmpipe allows 4). Each half is
// rendered into its own RenderTarget and copied to the screen pixel for pixel (kit/AntialiasHalves.h).
// Below each half a Magnifier (sec 11.4) shows the same window of the letter's stem edge enlarged:
// blocks of two values at left, graded blends at right.
// Differs from the book: RenderTargets of 1 and N samples, not glfwWindowHint(GLFW_SAMPLES): both at once.
// Keys and variants: see the registration below.
#include <cmath>
#include <vector>

#include "kit/AntialiasHalves.h"
#include "kit/Letter.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// The letter (exercise 4.5): 2-D points with per-vertex colours under a pixel-space view.
const char *letterVertexShader = R"(
    #version 410 core
    in vec2 point;
    in vec3 color;
    out vec3 vColor;
    uniform mat4 view;
    void main() {
        gl_Position = view * vec4(point, 0, 1);
        vColor = color;
    }
)";
const char *letterPixelShader = R"(
    #version 410 core
    in vec3 vColor;
    out vec4 pColor;
    void main() { pColor = vec4(vColor, 1); }
)";

constexpr float kLetterDegrees = 20;  // turned so that the letter's straight edges are slanted

class Supersample : public AntialiasHalves {
private:
    Program letterProgram;
    VertexArray letterVao;
    Buffer letterBuffer, letterElements;
    std::vector<vec2> letterPoints;

    // The letter's points and colours in one buffer, its triangles in another.
    bool InitPicture() override {
        letterProgram.Reset(LinkProgramViaCode(&letterVertexShader, &letterPixelShader));
        if (!letterProgram) return false;
        letterPoints = letter::UnitPoints(1);
        letterVao.Create();
        size_t sizePts = letterPoints.size() * sizeof(vec2), sizeCol = sizeof(letter::colors);
        letterBuffer.Create(GL_ARRAY_BUFFER, nullptr, sizePts + sizeCol);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sizePts), letterPoints.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sizePts), GLsizeiptr(sizeCol), letter::colors);
        letterElements.Create(GL_ELEMENT_ARRAY_BUFFER, letter::triangles, sizeof(letter::triangles));
        VertexAttribPointer(letterProgram, "point", 2, 0, size_t(0));
        VertexAttribPointer(letterProgram, "color", 3, 0, sizePts);
        glBindVertexArray(0);
        return true;
    }
    mat4 LetterModel() const {
        vec2 c;
        float s;
        PicturePlace(c, s);
        return Translate(c.x, c.y, 0) * RotateZ(kLetterDegrees + turn) * Scale(s);
    }
    // The middle of the stem's long left edge (vertices 0 to 9) in the left half's pixels.
    int2 MagnifierStart() const override {
        vec2 m = .5f * (letterPoints[0] + letterPoints[9]);
        vec4 p = LetterModel() * vec4(m.x, m.y, 0, 1);
        return int2(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    // The same letter in both halves: only the target's sub-pixels differ.
    void DrawPicture(bool) override {
        glUseProgram(letterProgram);
        SetUniform(letterProgram, "view", ScreenMode(HalfWidth(), HalfHeight()) * LetterModel());
        letterVao.Bind();
        glDrawElements(GL_TRIANGLES, 3 * letter::nTriangles, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
};

ABINITIO_DEMO(Supersample,
              {.id = "supersample",
               .chapter = 13,
               .section = "13.2",
               .title = "Super-sampling: a letter single-sampled (left) and multisampled (right)",
               .keys = "1/2/4/8: sub-pixels requested (clamped to GL_MAX_SAMPLES); M: magnifiers; "
                       "drag a magnifier's source window; wheel: turn the letter"});

}  // namespace

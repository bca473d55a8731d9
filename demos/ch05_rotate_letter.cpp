// ch05_rotate_letter.cpp — Exercise: A Rotating Letter (book section 5.3)
// The colourful letter of exercise 4.5 on grey, rotated counter-clockwise about its centre by the
// vertex shader (equation 5.2) through a radAng uniform that grows with elapsed time, 30 deg/s.
// Bonus 2's keys change the speed; bonus 3: a speed change never makes the angle jump, because the
// angle reached is kept as the new starting angle from the moment of the key.
// Keys and variants: see the registration below.
#include <cmath>

#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "kit/Letter.h"
#include "kit/LetterScenes.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

// The point is scaled and rotated about the origin (the letter's centre), then moved to centre.
const char *vertexShader = R"(
    #version 410 core
    in vec2 point;
    in vec3 color;
    out vec4 vColor;
    uniform float radAng = 0;          // rotation in radians
    uniform float scale = 1;
    uniform vec2 center = vec2(0);
    vec2 Rotate2D(vec2 v) {
        float c = cos(radAng), s = sin(radAng);
        return vec2(c * v.x - s * v.y, s * v.x + c * v.y);
    }
    void main() {
        gl_Position = vec4(center + scale * Rotate2D(point), 0, 1);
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

const float defaultDegPerSec = 30;

class RotateLetter : public Demo {
public:
    // Builds the program and the letter's vertex and element buffers.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::vector<vec2> points = letter::UnitPoints(letter_scenes::kRotateLetterUnitSize);
        size_t sPoints = points.size() * sizeof(vec2), sColors = sizeof(letter::colors);
        vao.Create();
        vertices.Create(GL_ARRAY_BUFFER, nullptr, sPoints + sColors);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(sPoints), points.data());
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(sPoints), GLsizeiptr(sColors), letter::colors);
        VertexAttribPointer(program, "point", 2, 0, size_t(0));
        VertexAttribPointer(program, "color", 3, 0, sPoints);
        elements.Create(GL_ELEMENT_ARRAY_BUFFER, letter::triangles, sizeof(letter::triangles));
        return true;
    }
    // The angle in degrees at time t: the angle at the last speed change plus the turn since.
    double Degrees(double t) const { return startDeg + degPerSec * (t - startTime); }
    // Clears to grey and draws the letter (or four) rotated by the elapsed-time angle.
    void Display(double time) override {
        glClearColor(.5f, .5f, .5f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        vao.Bind();
        float radAng = float(Degrees(time) * M_PI / 180);
        int nIndices = 3 * letter::nTriangles;
        if (VariantIs("multi")) {
            // Half-size letters in the four quadrants; each turns about its own centre.
            const vec2 centers[] = {{-.5f, .5f}, {.5f, .5f}, {-.5f, -.5f}, {.5f, -.5f}};
            SetUniform(program, "scale", .5f);
            for (int i = 0; i < 4; i++) {
                bool clockwise = i == 1 || i == 2;
                SetUniform(program, "center", centers[i]);
                SetUniform(program, "radAng", clockwise ? -radAng : radAng);
                glDrawElements(GL_TRIANGLES, nIndices, GL_UNSIGNED_INT, nullptr);
            }
            return;
        }
        // Bonus 1: the scale swings between 1 and 0.5 every 4 s, starting full size.
        float scale = VariantIs("scale") ? float(.75 + .25 * std::cos(time * M_PI / 2)) : 1.f;
        SetUniform(program, "scale", scale);
        SetUniform(program, "center", vec2(0, 0));
        SetUniform(program, "radAng", radAng);
        glDrawElements(GL_TRIANGLES, nIndices, GL_UNSIGNED_INT, nullptr);
    }
    // Bonus 2 speed control; bonus 3: re-base the angle at the key's time so it does not jump.
    void Key(int key, int) override {
        if (key != 'A' && key != 'D' && key != 'R' && key != 'S') return;
        startDeg = Degrees(Now());
        startTime = Now();
        switch (key) {
            case 'A':
                degPerSec *= 1.3;
                break;
            case 'D':
                degPerSec *= .7;
                break;
            case 'R':
                degPerSec *= -1;
                break;
            case 'S':
                degPerSec = degPerSec < 0 ? -defaultDegPerSec : defaultDegPerSec;
                break;
        }
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertices, elements;
    double degPerSec = defaultDegPerSec, startDeg = 0, startTime = 0;
};

ABINITIO_DEMO(
    RotateLetter,
    {.id = "rotate-letter",
     .chapter = 5,
     .section = "5.3",
     .title = "A rotating letter",
     .keys = "A: faster (x1.3), D: slower (x0.7), R: reverse, S: reset to 30 deg/s (same direction)",
     .variants = {{"scale",
                   "bonus 1: the letter also shrinks and grows (x1 at t = 0, x0.5 at 2 s, period 4 s)"},
                  {"multi",
                   "bonus 4: four letters, each about its own centre, diagonal pairs turning opposite ways"}},
     .animates = true});

}  // namespace

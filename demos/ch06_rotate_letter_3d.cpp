// ch06_rotate_letter_3d.cpp — Exercise: RotateLetter3D (book section 6.6)
// The colourful letter on grey, transformed by a mat4 view uniform built from the mouse:
// dragging rotates it about Y (horizontal drag) and X (vertical drag), .3 degrees per pixel,
// continuing from where the last drag ended; shift-drag moves it (bonus 1), and the wheel rolls
// it about Z (bonus 2, 10 degrees per notch). The book's tranSpeed of .01 per pixel makes the
// letter outrun the cursor (2-3 times in a 400-600 pixel window); here a move is scaled by the
// window size instead, so the letter follows the cursor exactly. Rotated out of the screen's plane
// it shows foreshortened, and after half a turn about Y or X it is seen mirrored from behind.
// "Ups and Downs": mouse y here is already up (origin lower left), so dragging up moves the
// letter up, and a vertical drag turns the side under the cursor the way the cursor goes.
// Differs from the book: shift-drag moves by the window's size, not tranSpeed .01/pixel: it keeps up.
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
    uniform mat4 view;
    void main() {
        gl_Position = view * vec4(point, 0, 1);   // promoted to 4D: z = 0, w = 1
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

const float rotSpeed = .3f;  // degrees of rotation per pixel dragged
const float rollSpeed = 10;  // degrees of roll per wheel notch

class RotateLetter3D : public Demo {
public:
    // Builds the program and the letter's buffers; small enough to stay in view as it turns.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::vector<vec2> points = letter::UnitPoints(letter_scenes::kRotateLetter3DUnitSize);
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
    // Clears colour and depth, then draws the letter through the view the mouse has made.
    void Display(double) override {
        glClearColor(.5f, .5f, .5f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        // rotNew.x turns about Y and rotNew.y about X; roll is applied after, then the move.
        mat4 view = Translate(tranNew) * RotateZ(roll) * RotateY(rotNew.x) * RotateX(rotNew.y);
        SetUniform(program, "view", view);
        vao.Bind();
        glDrawElements(GL_TRIANGLES, 3 * letter::nTriangles, GL_UNSIGNED_INT, nullptr);
        glDisable(GL_DEPTH_TEST);
    }
    // Down remembers where the drag starts; up keeps the rotation and move reached.
    void MouseButton(float x, float y, int button, bool down, int) override {
        if (button != MouseLeft) return;
        dragging = down;
        if (down) {
            mouseDown = vec2(x, y);
        } else {
            rotOld = rotNew;
            tranOld = tranNew;
        }
    }
    // A drag moves the letter (shift) or turns it, in proportion to the pixels dragged.
    void MouseMove(float x, float y, int mods) override {
        if (!dragging) return;
        vec2 dif = vec2(x, y) - mouseDown;
        // Clip space spans 2 units across the window: 2/width per pixel keeps pace with the cursor.
        if (mods & ModShift) {
            tranNew = tranOld + vec3(2 * dif.x / Width(), 2 * dif.y / Height(), 0);
        } else {
            // The book's rotOld + rotSpeed * dif with its y-down mouse: right turns the near side
            // right (+Y), up turns the near side up (-X).
            rotNew = rotOld + rotSpeed * vec2(dif.x, -dif.y);
        }
    }
    // Bonus 2: each wheel notch rolls the letter about Z (counter-clockwise for positive spin).
    void MouseWheel(float spin, int) override { roll += rollSpeed * spin; }

private:
    Program program;
    VertexArray vao;
    Buffer vertices, elements;
    bool dragging = false;
    vec2 mouseDown, rotOld, rotNew;  // rot.x: degrees about Y; rot.y: degrees about X
    vec3 tranOld, tranNew;
    float roll = 0;
};

ABINITIO_DEMO(RotateLetter3D, {.id = "rotate-letter-3d",
                               .chapter = 6,
                               .section = "6.6",
                               .title = "Rotate a letter in 3D with the mouse",
                               .keys = "drag: rotate about X and Y; shift-drag: move; wheel: roll about Z",
                               .variants = {}});

}  // namespace

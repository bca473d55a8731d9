// ch07_extruded_letter.cpp — Bonus 2 of exercise 7.6: the 2D letter extruded into a 3D solid
// The colourful letter of chapter 4 (kit/Letter.h) becomes a slab: a front face at z = +depth
// and a back face at z = -depth, both from the letter's triangles (the back wound the other way),
// and a side wall of two triangles along every outline edge — the edges that only one triangle
// uses. The walls are ivory, the faces keep the letter's colours; each wall quad has its own
// vertices with the wall's outward normal, and every surface is shaded by how squarely it faces a
// light above and to the right of the eye, so walls at different angles take different shades and
// the depth reads in perspective. It starts turned so the sides show.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "kit/ExtrudedLetterScene.h"
#include "kit/Letter.h"

using namespace abinitio;
using namespace abinitio::kit;

namespace {

const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    in vec3 color;
    in vec3 normal;
    out vec3 vColor;
    uniform mat4 modelview, persp;
    const vec3 light = normalize(vec3(.3, .5, 1));   // eye space: up, right and toward the viewer
    void main() {
        gl_Position = persp*modelview*vec4(point, 1);
        vec3 n = normalize((modelview*vec4(normal, 0)).xyz);   // no scale in modelview
        float intensity = .25 + .75*abs(dot(n, light));        // ambient + two-sided diffuse
        vColor = intensity*color;
    }
)";

const char *pixelShader = R"(
    #version 410 core
    in vec3 vColor;
    out vec4 pColor;
    void main() {
        pColor = vec4(vColor, 1);
    }
)";

struct Vertex {
    vec3 point, color, normal;
};

// Edges used by exactly one triangle, each directed as that triangle goes round (counter-clockwise
// seen from +z), so the letter's inside lies to the edge's left.
std::vector<int2> OutlineEdges() {
    std::map<std::pair<int, int>, int> uses;  // undirected edge (low id, high id) -> triangle count
    for (const int3 &t : letter::triangles)
        for (int k = 0; k < 3; k++) {
            int a = t[k], b = t[(k + 1) % 3];
            uses[{std::min(a, b), std::max(a, b)}]++;
        }
    std::vector<int2> outline;
    for (const int3 &t : letter::triangles)
        for (int k = 0; k < 3; k++) {
            int a = t[k], b = t[(k + 1) % 3];
            if (uses[{std::min(a, b), std::max(a, b)}] == 1) outline.push_back({a, b});
        }
    return outline;
}

class ExtrudedLetter : public Demo {
public:
    // Builds the solid: front, back and side walls as one vertex buffer and one triangle list.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, &pixelShader));
        if (!program) return Fail("cannot build the shader program");
        std::vector<vec2> p = letter::UnitPoints(1);
        std::vector<Vertex> vertices;
        std::vector<int3> triangles;
        // Front (+z) and back (-z): one copy of each letter vertex per face.
        for (float side : {1.f, -1.f}) {
            int base = int(vertices.size());
            for (int i = 0; i < letter::nPoints; i++)
                vertices.push_back({vec3(p[i], side * depth), letter::colors[i], vec3(0, 0, side)});
            for (const int3 &t : letter::triangles)
                triangles.push_back(side > 0 ? t + int3(base, base, base)
                                             : int3(t.i1, t.i3, t.i2) + int3(base, base, base));
        }
        const vec3 wallColor(.95f, .9f, .8f);
        // Walls: a quad (front a, front b, back b, back a) per outline edge, facing outward.
        for (int2 e : OutlineEdges()) {
            vec2 a = p[e.i1], b = p[e.i2], d = b - a;
            vec3 normal = normalize(vec3(d.y, -d.x, 0));  // right of a->b is outside
            int base = int(vertices.size());
            vertices.push_back({vec3(a, depth), wallColor, normal});
            vertices.push_back({vec3(b, depth), wallColor, normal});
            vertices.push_back({vec3(b, -depth), wallColor, normal});
            vertices.push_back({vec3(a, -depth), wallColor, normal});
            triangles.push_back({base, base + 3, base + 2});
            triangles.push_back({base, base + 2, base + 1});
        }
        nTriangles = int(triangles.size());
        vao.Create();
        vertexBuffer.Create(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(Vertex));
        indexBuffer.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(), triangles.size() * sizeof(int3));
        VertexAttribPointer(program, "point", 3, sizeof(Vertex), offsetof(Vertex, point));
        VertexAttribPointer(program, "color", 3, sizeof(Vertex), offsetof(Vertex, color));
        VertexAttribPointer(program, "normal", 3, sizeof(Vertex), offsetof(Vertex, normal));
        return true;
    }

    // The solid in perspective, depth-tested, turned and moved as the mouse says.
    void Display(double) override {
        glClearColor(.45f, .5f, .55f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        mat4 persp = Perspective(30, float(Width()) / float(Height()), .001f, 500);
        mat4 modelview = Translate(tranNew) * RotateY(rotNew.x) * RotateX(rotNew.y);
        glUseProgram(program);
        SetUniform(program, "modelview", modelview);
        SetUniform(program, "persp", persp);
        vao.Bind();
        glDrawElements(GL_TRIANGLES, 3 * nTriangles, GL_UNSIGNED_INT, nullptr);
    }

    // Press remembers where the drag starts; release keeps the rotation and translation reached.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (button != MouseLeft) return;
        dragging = down;
        if (down) {
            mouseDown = vec2(x, y);
            tranSpeed =
                2 * std::abs(tranNew.z) * std::tan(Radians(15)) / float(Height());  // follow the cursor
        } else {
            rotOld = rotNew;
            tranOld = tranNew;
        }
    }

    // Drag rotates about Y (horizontal motion) and X (vertical); shift-drag translates.
    void MouseMove(float x, float y, int mods) override {
        if (!dragging) return;
        vec2 dif = vec2(x, y) - mouseDown;  // y up: dragging up turns the near side up
        if (mods & ModShift)
            tranNew = tranOld + tranSpeed * vec3(dif.x, dif.y, 0);
        else
            rotNew = rotOld + rotSpeed * vec2(dif.x, -dif.y);
    }

    // Dolly: wheel forward brings the letter nearer.
    void MouseWheel(float spin, int mods) override {
        tranNew.z += spin > 0 ? .25f : -.25f;
        tranOld.z = tranNew.z;
    }

private:
    Program program;
    VertexArray vao;
    Buffer vertexBuffer, indexBuffer;
    int nTriangles = 0;
    float depth = .3f;  // half the slab's thickness; the letter is 2 tall
    vec2 mouseDown, rotOld = extruded_letter_scene::kStartRotation, rotNew = rotOld;  // degrees
    vec3 tranOld = extruded_letter_scene::kStartTranslation, tranNew = tranOld;
    float rotSpeed = extruded_letter_scene::kRotSpeed, tranSpeed = .005f;  // per pixel dragged
    bool dragging = false;
};

ABINITIO_DEMO(ExtrudedLetter,
              {.id = "extruded-letter",
               .chapter = 7,
               .section = "7.6",
               .title = "Bonus 2: the letter extruded into 3D",
               .keys = "drag: rotate (about Y and X, .3 degree per pixel); shift-drag: move; wheel: dolly"});

}  // namespace

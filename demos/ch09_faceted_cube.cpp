// ch09_faceted_cube.cpp — Faceted shading of the cube (book sections 9.1-9.4, figures 9-4 and 9-6)
// Exercise 9.3 bonus 1 as in figure 9-4: left viewport, the original colourful cube of cube-persp
// (sec. 8.3), unlit; right viewport, the faceted cube: the cube as 24 vertices, 4 per face, each
// carrying its face's normal (sec. 9.2), its corner colours lit in the vertex shader by equation
// 9-1 (ambient + two-sided diffuse abs(N.L) + "specular" d^50) with an infinite light (the
// direction lightVec), so each corner's colour is scaled by its face's one intensity.
// Both go through the Camera (sec. 8.3), which starts with cube-persp's view.
// In the flat variant (`flat` qualifier) each face takes one corner's colour, its first corner that
// is not black. Stretching in z (S) makes the normals need the inverse transpose (sec. 9.2).
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "kit/Cube.h"
#include "kit/FacetedCubeScene.h"

using namespace abinitio;
using namespace abinitio::kit;
using namespace abinitio::kit::faceted_cube_scene;  // the starting view, cube size, light

namespace {

// Sec. 9.2 and 9.4's vertex shader; INTERP (smooth or flat) is defined ahead of it.
const char *vertexBody = R"(
    layout(location = 0) in vec3 point;    // fixed locations: both programs share one VAO
    layout(location = 1) in vec3 color;
    layout(location = 2) in vec3 normal;
    INTERP out vec3 vColor;
    uniform mat4 modelview;
    uniform mat4 persp;
    uniform vec3 lightVec = vec3(1, .5, -1);   // direction to an infinitely distant light, eye space
    uniform bool colorful = true;              // the corner's colour, or else faceColor
    uniform vec3 faceColor = vec3(1);
    uniform bool lit = true;
    void main() {
        // set gl_Position to input point transformed by both matrices:
        gl_Position = persp*modelview*vec4(point, 1);
        // transform normal by modelview (its inverse transpose, as S stretches the cube
        // differentially), set to unit length:
        vec3 xnormal = normalize(transpose(inverse(mat3(modelview)))*normal);
        // ensure light vector is unit length:
        vec3 vlight = normalize(lightVec);
        // set ambient, two-sided diffuse, and specular coefficients:
        float a = .1;
        float d = abs(dot(xnormal, vlight));
        float s = pow(d, 50);
        // set intensity and output color:
        float intensity = lit ? clamp(a+d+s, 0, 1) : 1;
        vColor = intensity*(colorful ? color : faceColor);
    }
)";

const char *pixelBody = R"(
    INTERP in vec3 vColor;
    out vec4 pColor;
    void main() {
        pColor = vec4(vColor, 1);
    }
)";

// Links the shaders with vColor interpolated across each triangle (smooth) or taken from the
// provoking vertex (flat); GLSL 4.10 wants the qualifier to match in both stages.
GLuint BuildProgram(const char *interpolation) {
    std::string head = std::string("#version 410 core\n#define INTERP ") + interpolation + "\n";
    std::string vertex = head + vertexBody, pixel = head + pixelBody;
    const char *v = vertex.c_str(), *p = pixel.c_str();
    return LinkProgramViaCode(&v, &p);
}

// The faceted vertices (kit/Cube.h); for the flat variant each face's first vertex, the
// provoking one of both its triangles, takes the face's first corner colour that is not black.
std::vector<cube::Vertex> Vertices(bool flat) {
    std::vector<cube::Vertex> vertices = cube::FacetedVertices();
    if (flat)
        for (size_t v = 0; v < vertices.size(); v += 4)
            for (size_t k = v; k < v + 4; k++)
                if (vertices[k].color != vec3(0, 0, 0)) {
                    vertices[v].color = vertices[k].color;
                    break;
                }
    return vertices;
}

class FacetedCube : public Demo {
public:
    // Builds both programs (the flat one for the variant) and two 24-vertex buffers: the
    // original colours, and the flat variant's (each face's provoking vertex has the face's colour).
    bool Init() override {
        smooth.Reset(BuildProgram("smooth"));
        flat.Reset(BuildProgram("flat"));
        if (!smooth || !flat) return Fail("cannot build the shader programs");
        std::vector<int3> triangles = cube::FacetedTriangles();
        for (int i = 0; i < 2; i++) {
            std::vector<cube::Vertex> vertices = Vertices(i == 1);
            vaos[i].Create();
            if (i == 0)
                indexBuffer.Create(GL_ELEMENT_ARRAY_BUFFER, triangles.data(),
                                   triangles.size() * sizeof(int3));
            else
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer);  // element binding is per VAO
            vertexBuffers[i].Create(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(cube::Vertex));
            // Both programs fix the same attribute locations in the shader, so one set serves both.
            VertexAttribPointer(smooth, "point", 3, sizeof(cube::Vertex), offsetof(cube::Vertex, point));
            VertexAttribPointer(smooth, "color", 3, sizeof(cube::Vertex), offsetof(cube::Vertex, color));
            VertexAttribPointer(smooth, "normal", 3, sizeof(cube::Vertex), offsetof(cube::Vertex, normal));
        }
        return true;
    }

    // The camera sees one viewport: half the window's width.
    void Resize(int width, int height) override { camera.Resize(std::max(1, width / 2), height); }

    // The original colourful cube on the left, the lit faceted cube on the right.
    void Display(double) override {
        glClearColor(.45f, .5f, .55f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        int halfWidth = std::max(1, Width() / 2);  // a 1-pixel-wide window still has a viewport
        mat4 modelview = camera.modelview * Scale(cubeSize, cubeSize, cubeStretch);
        auto draw = [&](GLuint program, bool colorful, bool lit) {
            vaos[program == flat ? 1 : 0].Bind();
            glUseProgram(program);
            SetUniform(program, "modelview", modelview);
            SetUniform(program, "persp", camera.persp);
            SetUniform(program, "lightVec", kLightVec);
            SetUniform(program, "colorful", colorful);
            SetUniform(program, "faceColor", vec3(1, 1, 1));
            SetUniform(program, "lit", lit);
            glDrawElements(GL_TRIANGLES, 3 * 2 * cube::nFaces, GL_UNSIGNED_INT, nullptr);
        };
        glViewport(0, 0, halfWidth, Height());  // left half: the original colourful cube, unlit
        draw(smooth, true, false);
        glViewport(halfWidth, 0, halfWidth, Height());  // right half: faceted, lit
        draw(VariantIs("flat") ? flat : smooth, !VariantIs("one-colour"), true);
        glViewport(0, 0, Width(), Height());
    }

    // Press starts a camera drag in the viewport under the cursor; release ends it.
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        if (button != MouseLeft) return;
        if (down) {
            xOffset = x >= Width() / 2 ? float(Width() / 2) : 0;
            camera.SetSpeed(2 * std::abs(camera.GetTran().z) * std::tan(Radians(camera.GetFOV() / 2)) /
                            float(Height()));
        }
        CameraButton(camera, x - xOffset, y, button, down, mods);
    }

    // Drag rotates (arcball, level horizon); shift-drag translates.
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x - xOffset, y, mods); }

    // Dolly (shift: roll about the view axis).
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }

    // F / shift-F: field of view; S / shift-S: z stretch.
    void Key(int key, int mods) override {
        bool shift = mods & ModShift;
        if (key == 'F') {
            float fov = camera.GetFOV() + (shift ? -5 : 5);
            camera.SetFOV(fov < 5 ? 5 : fov > 150 ? 150 : fov);
        }
        if (key == 'S') {
            cubeStretch *= shift ? .9f : 1.1f;
            cubeStretch = cubeStretch < .02f ? .02f : cubeStretch;
        }
    }

private:
    Program smooth, flat;
    VertexArray vaos[2];  // original colours; flat variant's colours
    Buffer vertexBuffers[2], indexBuffer;
    float cubeSize = kCubeSize, cubeStretch = cubeSize;
    Camera camera{250, 500, kCameraRotation, kCameraTranslation, kFov};  // sized by Resize
    float xOffset = 0;  // left edge of the viewport the current drag started in
};

ABINITIO_DEMO(FacetedCube,
              {.id = "faceted-cube",
               .chapter = 9,
               .section = "9.2",
               .title = "Faceted shading: colourful cube and faceted cube",
               .keys = "drag: rotate; shift-drag: move; wheel: dolly; F / shift-F: field of view; "
                       "S / shift-S: stretch / unstretch in z",
               .variants = {{"flat", "bonus 2 (figure 9-6): the right cube flat-shaded, one colour per face"},
                            {"one-colour",
                             "bonus 2 (figure 9-6): the right cube faceted in white, one shade per face"}}});

}  // namespace

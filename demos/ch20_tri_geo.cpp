// ch20_tri_geo.cpp — Geometry Creation (book section 20.1, 20-Demo-TriGeo)
// One equilateral triangle in the xy-plane is the only geometry sent to OpenGL; the geometry shader adds
// a fourth vertex above its centre (at the height of a regular tetrahedron) and emits four triangles, each
// in its own colour (red: the original, green, blue, cyan: the new ones) with its own face normal, so a
// faceted, lit tetrahedron appears. A GL_PRIMITIVES_GENERATED query counts what the geometry shader
// emitted, shown in the corner (and in Status()): 1 triangle in, 4 out.
// Differs from the book: lit varyings are `centroid`, so an outline pixel is shaded from inside its triangle.
// Keys and variants: see the registration below.
#include <algorithm>
#include <cmath>
#include <string>

#include "abinitio/Camera.h"
#include "abinitio/CameraControl.h"
#include "abinitio/Demo.h"
#include "abinitio/GLObjects.h"
#include "abinitio/Text.h"

using namespace abinitio;

namespace {

const vec3 background(.18f, .2f, .24f);

const char *vertexShader = R"(
    #version 410 core
    in vec3 point;
    out vec3 vPoint;
    void main() { vPoint = point; }  // the geometry shader transforms
)";

// Book's geometry shader, with the exercise's bipyramid behind a uniform; normals point outward.
const char *geometryShader = R"(
    #version 410 core
    layout (triangles) in;
    layout (triangle_strip, max_vertices = 18) out;
    uniform mat4 modelview, persp;
    uniform bool bipyramid = false;
    in vec3 vPoint[];
    centroid out vec3 gPoint, gNormal, gColor;
    void EmitTriangle(vec3 v0, vec3 v1, vec3 v2, vec3 color) {
        vec3 n = cross(v1 - v0, v2 - v1);  // counter-clockwise seen from outside
        gNormal = normalize((modelview * vec4(n, 0)).xyz);
        gColor = color;
        vec3 v[3] = vec3[3](v0, v1, v2);
        for (int i = 0; i < 3; i++) {
            gPoint = (modelview * vec4(v[i], 1)).xyz;
            gl_Position = persp * vec4(gPoint, 1);
            EmitVertex();
        }
        EndPrimitive();
    }
    void main() {
        vec3 center = (vPoint[0] + vPoint[1] + vPoint[2]) / 3;
        vec3 n = normalize(cross(vPoint[1] - vPoint[0], vPoint[2] - vPoint[1]));
        float s = length(vPoint[1] - vPoint[0]);
        vec3 top = center + s * sqrt(2.) / sqrt(3.) * n;  // regular tetrahedron's apex
        if (!bipyramid) {
            EmitTriangle(vPoint[2], vPoint[1], vPoint[0], vec3(1, 0, 0));  // original, facing away from apex
            EmitTriangle(vPoint[0], vPoint[1], top, vec3(0, 1, 0));
            EmitTriangle(vPoint[1], vPoint[2], top, vec3(0, 0, 1));
            EmitTriangle(vPoint[2], vPoint[0], top, vec3(0, 1, 1));
        }
        else {
            vec3 bottom = center - s * sqrt(2.) / sqrt(3.) * n;
            EmitTriangle(vPoint[0], vPoint[1], top, vec3(0, 1, 0));
            EmitTriangle(vPoint[1], vPoint[2], top, vec3(0, 0, 1));
            EmitTriangle(vPoint[2], vPoint[0], top, vec3(0, 1, 1));
            EmitTriangle(vPoint[1], vPoint[0], bottom, vec3(1, 0, 0));
            EmitTriangle(vPoint[2], vPoint[1], bottom, vec3(1, 0, 1));
            EmitTriangle(vPoint[0], vPoint[2], bottom, vec3(1, 1, 0));
        }
    }
)";

const char *pixelShader = R"(
    #version 410 core
    centroid in vec3 gPoint, gNormal, gColor;
    uniform vec3 light = vec3(-1, 2, 3);
    out vec4 pColor;
    void main() {
        vec3 N = normalize(gNormal), L = normalize(light - gPoint), E = normalize(gPoint);
        vec3 R = reflect(L, N);
        float d = abs(dot(N, L)), s = pow(max(0, dot(R, E)), 30);
        pColor = vec4(clamp((.2 + .7 * d) * gColor + .3 * s, 0, 1), 1);
    }
)";

class TriGeo : public Demo {
public:
    // Buffers the three points of one triangle; the program is vertex, geometry and pixel stages.
    bool Init() override {
        program.Reset(LinkProgramViaCode(&vertexShader, nullptr, nullptr, &geometryShader, &pixelShader));
        if (!program) return Fail("tri-geo shaders: " + LastShaderError());
        float h = 1 / std::sqrt(3.f);
        vec3 points[] = {{.5f, -h / 2, 0}, {0, h, 0}, {-.5f, -h / 2, 0}};  // the book's triangle
        vao.Create();
        vbo.Create(GL_ARRAY_BUFFER, points, sizeof(points));
        VertexAttribPointer(program, "point", 3, 0, size_t(0));
        glBindVertexArray(0);
        query.Create();
        // From just off the apex (faces are visible only within 19.5 degrees of it): the three new faces.
        camera.SetModelview(Translate(0, 0, -3.5f) * RotateX(6) * RotateY(-8) * RotateZ(20));
        return true;
    }
    void Resize(int width, int height) override { camera.Resize(width, height); }
    // Draws the single triangle, counting the primitives the geometry shader makes of it.
    void Display(double) override {
        glClearColor(background.x, background.y, background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glUseProgram(program);
        // the tetrahedron's centroid is a quarter of its height above the triangle: centre it
        SetUniform(program, "modelview", camera.modelview * Translate(0, 0, -.2f));
        SetUniform(program, "persp", camera.persp);
        SetUniform(program, "bipyramid", VariantIs("bipyramid"));
        vao.Bind();
        glBeginQuery(GL_PRIMITIVES_GENERATED, query);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glEndQuery(GL_PRIMITIVES_GENERATED);
        glBindVertexArray(0);
        GLuint generated = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &generated);  // waits: a tiny draw
        status = "1 triangle in, " + std::to_string(generated) + " out";
        float size = std::clamp(float(Height()) / 22, 8.f, 18.f);
        RenderText(size * .6f, Height() - 1.5f * size, vec3(1, 1, 1), size, "%s", status.c_str());
    }
    void MouseButton(float x, float y, int button, bool down, int mods) override {
        CameraButton(camera, x, y, button, down, mods);
    }
    void MouseMove(float x, float y, int mods) override { CameraMove(camera, x, y, mods); }
    void MouseWheel(float spin, int mods) override { CameraWheel(camera, spin, mods); }

private:
    Program program;
    VertexArray vao;
    Buffer vbo;
    Query query;
    Camera camera{1, 1};  // its view is set in Init
};

ABINITIO_DEMO(TriGeo,
              {.id = "tri-geo",
               .chapter = 20,
               .section = "20.1",
               .title = "Geometry creation: a tetrahedron emitted by the geometry shader from one triangle",
               .keys = "drag: rotate; shift-drag or right-drag: move; wheel: dolly",
               .variants = {
                   {"bipyramid",
                    "exercise 20.1: a vertex above and one below the centre: six triangles from one"}}});

}  // namespace

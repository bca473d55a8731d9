// ch03_raytrace.cpp — A Test Program: ray tracing in the pixel shader (book sections 3.2-3.3, figure 3-5)
// A room of six coloured walls (the floor checkered) holds three spheres, the middle one a mirror;
// one point light (a small bulb, seen in the mirror) casts shadows. Every pixel is shaded by
// raytrace.glsl; the vertex shader only covers the window with one quad from gl_VertexID. The two
// outer spheres revolve about the centre of mass of all three at 60 degrees a second (the book's
// Display). The pixel shader is read from demos/shaders/raytrace.glsl when run from the source tree
// and rebuilt when that file is saved; a broken edit keeps the last good shader and shows the error
// in the title.
// Keys and variants: see the registration below.
#include <cmath>
#include <cstdio>

#include "abinitio/Demo.h"
#include "abinitio/Embedded.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ShaderFile.h"

using namespace abinitio;

namespace {

// The quad's corners come from gl_VertexID (sec. 3.2), drawn as a triangle fan in core profile.
const char *quadVertexShader = R"(
    #version 410 core
    const vec2 pts[4] = vec2[4](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(1, -1));
    void main() {
        gl_Position = vec4(pts[gl_VertexID], 0, 1);
    }
)";

// One light, six walls (a cube of side 6; each plane's normal faces into the room), three spheres.
const vec3 light(0.9f, 2.5f, -0.4f);
const vec4 planes[6] = {vec4(1, 0, 0, 3),  vec4(-1, 0, 0, 3), vec4(0, 1, 0, 3),
                        vec4(0, -1, 0, 3), vec4(0, 0, -1, 3), vec4(0, 0, 1, 3)};
// The middle sphere (the mirror) stands on the axis through the centre of mass, so the outer two
// circle it; they are far enough from that axis to clear it at any height, which lets it bounce.
const vec4 spheres[3] = {vec4(-1.6f, -1.3f, 0.9f, 0.55f), vec4(0, -1.0f, 0.8f, 0.95f),
                         vec4(1.6f, -1.6f, 0.7f, 0.45f)};
const float floorY = -3, bounceHeight = 2.3f, bouncePeriod = 1.3f;  // seconds from floor to floor

class RayTrace : public Demo {
public:
    // Builds the program from raytrace.glsl (the file when run from the source tree, else the embedded copy).
    bool Init() override {
        std::string file = FindShaderFile("raytrace.glsl", ABINITIO_SOURCE_DIR);
        if (!shader.Create(quadVertexShader, file, EmbeddedText("raytrace.glsl"), Now()))
            return Fail("cannot build the ray-tracing shader");
        status = shader.Status();
        vao.Create();  // core profile draws only with a vertex array bound, even an empty one
        return true;
    }
    // Moves the spheres for this time and ray-traces every pixel.
    void Display(double time) override {
        shader.Update(time);  // rebuild if raytrace.glsl was saved
        status = shader.Status();
        GLuint program = shader.program();
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program);
        // Window size, walls, light; viewPoint and viewDirection keep the shader's defaults.
        SetUniform(program, "windowWidth", float(Width()));
        SetUniform(program, "windowHeight", float(Height()));
        SetUniform4v(program, "planes", 6, &planes[0].x);
        SetUniform(program, "light", light);
        SetUniform(program, "mode", VariantIs("mirrors") ? 1 : VariantIs("glass") ? 2 : 0);
        vec4 moved[3];
        MoveSpheres(time, moved);
        SetUniform4v(program, "spheres", 3, &moved[0].x);
        vao.Bind();
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);  // shade every pixel
    }

private:
    // Revolves the spheres about their centre of mass (about y) at 60 degrees per second, or, in the
    // bounce variant, drops the middle one onto the floor repeatedly instead.
    void MoveSpheres(double time, vec4 moved[3]) const {
        vec4 ave = (spheres[0] + spheres[1] + spheres[2]) / 3;
        vec3 com(ave.x, ave.y, ave.z);
        float a = float(-60 * time * 3.14159265358979 / 180), c = std::cos(a), s = std::sin(a);
        for (int i = 0; i < 3; i++) {
            // move the origin to the centre of mass, rotate, move back
            vec3 q = vec3(spheres[i].x, spheres[i].y, spheres[i].z) - com;
            vec3 xq = vec3(q.x * c - q.z * s, q.y, q.x * s + q.z * c) + com;
            moved[i] = vec4(xq.x, xq.y, xq.z, spheres[i].w);
        }
        if (VariantIs("bounce")) {
            // A parabola in each period, as under gravity: it leaves the floor, rises, falls back.
            double u = std::fmod(time, bouncePeriod) / bouncePeriod;
            float r = spheres[1].w;
            moved[1] =
                vec4(spheres[1].x, floorY + r + bounceHeight * float(4 * u * (1 - u)), spheres[1].z, r);
        }
    }
    ReloadableProgram shader;
    VertexArray vao;
};

ABINITIO_DEMO(
    RayTrace,
    {.id = "raytrace",
     .chapter = 3,
     .section = "3.2",
     .title = "Ray tracing in the pixel shader",
     .keys = "edit demos/shaders/raytrace.glsl to change the picture",
     .variants =
         {{"mirrors", "exercise 1: all spheres reflective, up to five bounces"},
          {"glass",
           "exercise 2: the middle sphere is glass (index 1.5): the room shows through it upside down"},
          {"bounce", "exercise 3: the middle sphere bounces instead of orbiting"}},
     .animates = true});

}  // namespace

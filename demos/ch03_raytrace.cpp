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
#include "kit/RaytraceScene.h"

using namespace abinitio;
using namespace abinitio::kit::raytrace_scene;  // the eye, light, walls, spheres and their motion

namespace {

// The quad's corners come from gl_VertexID (sec. 3.2), drawn as a triangle fan in core profile.
const char *quadVertexShader = R"(
    #version 410 core
    const vec2 pts[4] = vec2[4](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(1, -1));
    void main() {
        gl_Position = vec4(pts[gl_VertexID], 0, 1);
    }
)";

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
        // Window size, eye, walls, light.
        SetUniform(program, "windowWidth", float(Width()));
        SetUniform(program, "windowHeight", float(Height()));
        SetUniform(program, "viewPoint", kViewPoint);
        SetUniform(program, "viewDirection", kViewDirection);
        SetUniform(program, "fieldOfView", kFieldOfView);
        SetUniform4v(program, "planes", 6, &kPlanes[0].x);
        SetUniform(program, "light", kLight);
        SetUniform(program, "mode", VariantIs("mirrors") ? 1 : VariantIs("glass") ? 2 : 0);
        vec4 moved[3];
        MoveSpheres(time, VariantIs("bounce"), moved);
        SetUniform4v(program, "spheres", 3, &moved[0].x);
        vao.Bind();
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);  // shade every pixel
    }

private:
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

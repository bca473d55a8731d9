// Chapter 3 (ray tracing): the book's printed library calls, through its own headers and without a
// namespace, compile and do what the text says.
// Sections: 3.2 "Changes to the Application" (CompileShaderViaCode, CompileShaderViaFile,
// LinkProgram), 3.2 "Animation" (Display: SetUniform, SetUniform4v, vec3/vec4 arithmetic).
#include <gtest/gtest.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "BookGL.h"
#include "GLXtras.h"
#include "VecMat.h"

namespace {

// Sec. 3.2: the vertex shader with its four corners from gl_VertexID.
const char *quadVertexShader = R"(
  #version 130
  vec2 pts[] = vec2[4](vec2(-1, -1), vec2(-1,1), vec2(1,1), vec2(1, -1));
  void main() {
    gl_Position = vec4(pts[gl_VertexID], 0, 1);
   }
)";

// A stand-in for RayTrace.glsl with the book's uniforms: it shows the ones the test checks.
const char *rayTraceStandIn = R"(
  #version 130
  uniform float windowWidth, windowHeight;
  uniform vec4 planes[6];
  uniform vec4 spheres[3];
  uniform vec3 light;
  out vec4 pColor;
  void main() {
    vec2 q = gl_FragCoord.xy / vec2(windowWidth, windowHeight);  // 0..1 across the window
    if (q.x < .5) pColor = vec4(planes[5].w, light.z, spheres[2].w, 1);
    else pColor = vec4(spheres[1].x, q.y, 0, 1);
  }
)";

int winWidth = 40, winHeight = 20;
GLuint program = 0;
vec4 planes[6] = {vec4(1, 0, 0, 0),  vec4(-1, 0, 0, 0), vec4(0, 1, 0, 0),
                  vec4(0, -1, 0, 0), vec4(0, 0, 1, 0),  vec4(0, 0, -1, .25f)};
vec4 spheres[3] = {vec4(.2f, 0, 0, .1f), vec4(.5f, 0, 0, .1f), vec4(.5f, 0, .3f, .75f)};
vec3 light(0, 0, .5f);

// Sec. 3.2, as printed (#include <time.h> is at the top; the OCR's "c om" mended to com); xSpheres
// goes back to the test.
time_t start = clock();  // app start time

void Display(vec4 *out) {
    glUseProgram(program);
    // set window sizes, let viewPoint and viewDirection default
    SetUniform(program, "windowWidth", (float)winWidth);
    SetUniform(program, "windowHeight", (float)winHeight);
    // send planes, light to GPU
    SetUniform4v(program, "planes", 6, &planes[0].x);
    SetUniform(program, "light", light);
    vec4 ave = (spheres[0] + spheres[1] + spheres[2]) / 3;
    vec3 com(ave.x, ave.y, ave.z);  // center of mass
    // revolve spheres around center of mass
    float elapsed = (float)(clock() - start) / CLOCKS_PER_SEC;
    float a = 3.1415f * (-60.f * elapsed) / 180.f;  // 60 degrees/second
    float c = cos(a), s = sin(a);
    vec4 xSpheres[3];
    for (int i = 0; i < 3; i++) {
        // move origin to c.o.m., rotate, move back, set xSphere
        vec4 sph = spheres[i];
        vec3 q = vec3(sph.x, sph.y, sph.z) - com;
        vec3 xq = vec3(q.x * c - q.z * s, q.y, q.x * s + q.z * c) + com;
        xSpheres[i] = vec4(xq.x, xq.y, xq.z, sph.w);
    }
    // transfer 3 transformed spheres to shader, redraw
    SetUniform4v(program, "spheres", 3, &xSpheres[0].x);
    glDrawArrays(GL_QUADS, 0, 4);  // shade all pixels
    glFlush();
    for (int i = 0; i < 3; i++) out[i] = xSpheres[i];
}

// Sec. 3.2: the pixel shader read from a file, the inline vertex shader, linked; the uniforms
// reach it and the spheres revolve about their centre of mass, keeping their radii.
TEST(BookCh03, RayTraceProgramAndItsUniforms) {
    BOOK_GL_OR_SKIP(booktest::Profile::Compatibility);
    booktest::Target target(winWidth, winHeight);
    ASSERT_TRUE(target.Complete());
    // The book reads "RayTrace.glsl" from the working directory: run in a scratch one.
    auto previous = std::filesystem::current_path();
    auto scratch = std::filesystem::temp_directory_path() / "abinitio-book-ch03";
    std::filesystem::create_directories(scratch);
    std::filesystem::current_path(scratch);
    std::ofstream("RayTrace.glsl") << rayTraceStandIn;
    int v = CompileShaderViaCode(&quadVertexShader, GL_VERTEX_SHADER);
    int p = CompileShaderViaFile("RayTrace.glsl", GL_FRAGMENT_SHADER);
    program = LinkProgram(v, p);
    std::filesystem::current_path(previous);
    ASSERT_NE(v, 0);
    ASSERT_NE(p, 0);
    ASSERT_NE(program, 0u);
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);  // no vertex buffer: the corners come from gl_VertexID
    glBindVertexArray(vao);
    start = clock() - CLOCKS_PER_SEC / 2;  // half a second in: 30 degrees round
    vec4 xSpheres[3];
    Display(xSpheres);
    EXPECT_EQ(PrintGLErrors(), 0);
    booktest::Rgba left = booktest::Pixel(5, 10), right = booktest::Pixel(35, 10);
    EXPECT_NEAR(left.r, 64, 2) << "planes[5].w";
    EXPECT_NEAR(left.g, 128, 2) << "light.z";
    EXPECT_NEAR(left.b, 191, 2) << "spheres[2].w";
    EXPECT_NEAR(right.g, 128, 8) << "windowHeight: gl_FragCoord.y / windowHeight is .5 mid-window";
    vec3 com = vec3((spheres[0] + spheres[1] + spheres[2]) / 3);
    float turned = 0;
    for (int i = 0; i < 3; i++) {
        vec3 before = vec3(spheres[i]) - com, after = vec3(xSpheres[i]) - com;
        EXPECT_NEAR(length(after), length(before), 1e-4f) << "sphere " << i << " keeps its distance";
        EXPECT_FLOAT_EQ(xSpheres[i].w, spheres[i].w);
        turned = std::fmax(turned, length(after - before));
    }
    EXPECT_GT(turned, .01f) << "the spheres revolve";
    EXPECT_NEAR(right.r, int(std::lround(255 * xSpheres[1].x)), 4) << "spheres[1].x as sent";
    glDeleteVertexArrays(1, &vao);
    DeleteProgram(program);
}

}  // namespace

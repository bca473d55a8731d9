// ShaderFile (the raytrace demo's editable shader, sec 3.3): a changed file is reloaded, a broken one
// keeps the last good program and says why, and the editable copy is found under the source tree or
// $ABINITIO_SHADER_DIR.
#include <string>

#include "Harness.h"
#include "TestFiles.h"
#include "abinitio/GLObjects.h"
#include "abinitio/ShaderFile.h"

namespace abinitio::test {
namespace {

const char *testVertexShader = R"(
    #version 410 core
    const vec2 pts[4] = vec2[4](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(1, -1));
    void main() { gl_Position = vec4(pts[gl_VertexID], 0, 1); }
)";

std::string PixelShader(const char *colour) {
    return std::string("#version 410 core\nout vec4 pColor;\nvoid main() {\n    pColor = vec4(") + colour +
           ", 1);\n}\n";
}

// Draws program over a 16x16 target and returns the colour at its centre.
Rgb DrawCentre(GLuint program) { return Pixel(DrawFullWindow(program, 16, 16), 8, 8); }

TEST(ShaderFile, ReloadsOnChangeAndKeepsTheLastGoodProgramOnError) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    TempFolder dir("abinitio-shaderfile");
    std::string path = dir.path + "/pixel.glsl";
    WriteFile(path, PixelShader("1, 0, 0"), 0);
    QuietShaderErrors quiet;
    ReloadableProgram shader;
    ASSERT_TRUE(shader.Create(testVertexShader, path, nullptr, 0));
    EXPECT_EQ(shader.Path(), path);
    EXPECT_EQ(shader.Status(), "");
    GLuint first = shader.program();
    EXPECT_TRUE(Near(DrawCentre(first), 255, 0, 0, 0));
    EXPECT_FALSE(shader.Update(1.0)) << "nothing changed";

    // A syntax error on line 4 (the missing semicolon shows at the closing brace, line 5).
    WriteFile(path, "#version 410 core\nout vec4 pColor;\nvoid main() {\n    pColor = vec4(0, 1, 0, 1)\n}\n",
              10);
    EXPECT_FALSE(shader.Update(1.2)) << "checked again too soon";
    EXPECT_EQ(shader.Status(), "");
    EXPECT_FALSE(shader.Update(2.0));
    EXPECT_EQ(shader.program(), first) << "the last good program is kept";
    EXPECT_NE(shader.Status().find("pixel.glsl: compile error at line "), std::string::npos)
        << shader.Status();
    EXPECT_NE(shader.Status().find("kept the last good shader"), std::string::npos) << shader.Status();
    EXPECT_TRUE(Near(DrawCentre(shader.program()), 255, 0, 0, 0));

    // A valid change: a new program, a new colour, and the status clears.
    WriteFile(path, PixelShader("0, 0, 1"), 20);
    EXPECT_TRUE(shader.Update(3.0));
    EXPECT_NE(shader.program(), 0u);
    EXPECT_EQ(shader.Status(), "");
    EXPECT_TRUE(Near(DrawCentre(shader.program()), 0, 0, 255, 0));

    // A file that cannot be read at the start falls back to the built-in code, and says so.
    ReloadableProgram fallback;
    std::string fallbackCode = PixelShader("0, 1, 0");
    WriteFile(path, "#version 410 core\nthis is not GLSL\n", 30);
    ASSERT_TRUE(fallback.Create(testVertexShader, path, fallbackCode.c_str(), 0));
    EXPECT_NE(fallback.Status().find("using the built-in copy"), std::string::npos) << fallback.Status();
    EXPECT_TRUE(Near(DrawCentre(fallback.program()), 0, 255, 0, 0));
}

TEST(ShaderFile, FindsTheEditableCopy) {
    EXPECT_EQ(FindShaderFile("raytrace.glsl", ABINITIO_SOURCE_DIR),
              std::string(ABINITIO_SOURCE_DIR) + "/demos/shaders/raytrace.glsl");
    EXPECT_EQ(FindShaderFile("no-such-shader.glsl", ABINITIO_SOURCE_DIR), "");
    EXPECT_EQ(FindShaderFile("raytrace.glsl", ""), "") << "no source tree, no override: embedded only";
    TempFolder dir("abinitio-shaderdir");
    WriteFile(dir.path + "/raytrace.glsl", "// a copy", 0);
    ScopedEnv env("ABINITIO_SHADER_DIR", dir.path);
    EXPECT_EQ(FindShaderFile("raytrace.glsl", ABINITIO_SOURCE_DIR), dir.path + "/raytrace.glsl");
    EXPECT_EQ(FindShaderFile("other.glsl", ""), "") << "the override holds no other.glsl";
}

}  // namespace
}  // namespace abinitio::test

// GLXtras against a real context: error reports name the stage, line and source line; failed
// links return 0; uniforms reach GLSL as the same matrix; misspelt names are reported once.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>

#include "Harness.h"
#include "abinitio/GLObjects.h"

namespace abinitio::test {
namespace {

std::vector<std::string> messages;
void Collect(const std::string &m) { messages.push_back(m); }

// Routes shader errors into `messages` for the test's duration.
class ShaderErrors : public testing::Test {
protected:
    void SetUp() override {
        std::string error;
        ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
        messages.clear();
        SetShaderErrorHandler(Collect);
    }
    void TearDown() override { SetShaderErrorHandler(nullptr); }
};

const char *vertex = R"(#version 410 core
in vec2 point;
void main() { gl_Position = vec4(point, 0, 1); }
)";

TEST_F(ShaderErrors, CompileErrorNamesStageLineAndSource) {
    const char *pixel =
        "#version 410 core\nout vec4 pColor;\nvoid main() {\n    pColor = vec4(1, 0, 0, 1) + "
        "undefinedThing;\n}\n";
    EXPECT_EQ(LinkProgramViaCode(&vertex, &pixel), 0u);
    ASSERT_EQ(messages.size(), 1u);
    const std::string &m = messages[0];
    EXPECT_NE(m.find("pixel"), std::string::npos) << m;
    EXPECT_NE(m.find("line 4"), std::string::npos) << m;
    EXPECT_NE(m.find("pColor = vec4(1, 0, 0, 1) + undefinedThing;"), std::string::npos) << m;
    EXPECT_EQ(LastShaderError(), m);
}

TEST_F(ShaderErrors, FailedLinkReturnsZero) {
    // Compiles, but the function is declared and never defined: only the link can fail.
    const char *pixel =
        "#version 410 core\nout vec4 pColor;\nvec4 Missing();\nvoid main() { pColor = Missing(); }\n";
    EXPECT_EQ(LinkProgramViaCode(&vertex, &pixel), 0u);
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_NE(messages[0].find("link"), std::string::npos) << messages[0];
}

TEST_F(ShaderErrors, MissingShaderFileIsNamed) {
    EXPECT_EQ(CompileShaderViaFile("/nonexistent/shader.glsl", GL_FRAGMENT_SHADER), 0u);
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_NE(messages[0].find("/nonexistent/shader.glsl"), std::string::npos) << messages[0];
}

// A FIFO given as a shader file is refused at once (std::ifstream would wait for a writer forever).
TEST_F(ShaderErrors, FifoShaderFileIsRefusedWithoutBlocking) {
    std::string fifo = testing::TempDir() + "abinitio_shader_fifo_" + std::to_string(getpid());
    std::remove(fifo.c_str());
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(CompileShaderViaFile(fifo.c_str(), GL_FRAGMENT_SHADER), 0u);
    std::remove(fifo.c_str());
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_NE(messages[0].find(fifo + ": is a FIFO"), std::string::npos) << messages[0];
}

TEST_F(ShaderErrors, FiveStageFormAcceptsNullStages) {
    const char *pixel = "#version 410 core\nout vec4 pColor;\nvoid main() { pColor = vec4(1); }\n";
    const char *geometry = R"(#version 410 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
void main() { for (int i = 0; i < 3; i++) { gl_Position = gl_in[i].gl_Position; EmitVertex(); } EndPrimitive(); }
)";
    GLuint a = LinkProgramViaCode(&vertex, nullptr, nullptr, &geometry, &pixel);
    GLuint b = LinkProgramViaCode(&vertex, nullptr, nullptr, nullptr, &pixel);
    EXPECT_NE(a, 0u);
    EXPECT_NE(b, 0u);
    EXPECT_TRUE(messages.empty());
    DeleteProgram(a);
    DeleteProgram(b);
}

// Renders a 4x4 image whose pixel (col, row) is element [row][col] of a mat4 uniform as GLSL sees it.
TEST(GLXtras, MatrixUniformReachesGLSLAsTheSameMatrix) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    const char *quad = R"(#version 410 core
const vec2 pts[4] = vec2[4](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(1, -1));
void main() { gl_Position = vec4(pts[gl_VertexID], 0, 1); }
)";
    const char *pixel = R"(#version 410 core
uniform mat4 m;
out vec4 pColor;
void main() {
    int col = int(gl_FragCoord.x), row = int(gl_FragCoord.y);
    pColor = vec4(m[col][row], (m * vec4(1, 2, 3, 1))[row] / 16, 0, 1);  // GLSL indexes columns first
}
)";
    Program program(LinkProgramViaCode(&quad, &pixel));
    ASSERT_TRUE(program);
    mat4 m;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) m[i][j] = float(i * 4 + j) / 32;  // row i, column j
    ASSERT_TRUE(SetUniform(program, "m", m));
    Image image = DrawFullWindow(program, 4, 4);
    vec4 mp = m * vec4(1, 2, 3, 1);
    for (int row = 0; row < 4; row++)
        for (int col = 0; col < 4; col++) {
            EXPECT_NEAR(image.At(col, row)[0] / 255.0, m[row][col], 0.003) << "row " << row << " col " << col;
            EXPECT_NEAR(image.At(col, row)[1] / 255.0, mp[row] / 16, 0.003) << "M*p row " << row;
        }
}

TEST(GLXtras, MissingUniformIsReportedOnceAndReturnsFalse) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    const char *pixel =
        "#version 410 core\nuniform float used;\nout vec4 pColor;\nvoid main() { pColor = vec4(used); }\n";
    Program program(LinkProgramViaCode(&vertex, &pixel));
    ASSERT_TRUE(program);
    testing::internal::CaptureStderr();
    bool found = true;
    for (int frame = 0; frame < 5; frame++) found = SetUniform(program, "usde", 1.f) && found;  // misspelt
    EXPECT_TRUE(SetUniform(program, "used", 1.f));
    EXPECT_EQ(VertexAttribPointer(program, "pont", 2, 0, (void *)0), -1);
    std::string out = testing::internal::GetCapturedStderr();
    EXPECT_FALSE(found);
    size_t first = out.find("'usde'");
    ASSERT_NE(first, std::string::npos) << out;
    EXPECT_EQ(out.find("'usde'", first + 1), std::string::npos) << "reported more than once:\n" << out;
    EXPECT_NE(out.find("'pont'"), std::string::npos) << out;
}

// A GL out of memory fails every later call with the same message: it is printed once, all counted.
TEST(GLXtras, RepeatedGLErrorIsPrintedOnceAndCountedAll) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    EnableDebugOutput();
    ResetGLErrorCount();
    const char *message = "out of memory allocating a 16384x16384 renderbuffer (test)";
    testing::internal::CaptureStderr();
    for (int i = 0; i < 18; i++)
        glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_ERROR, 1, GL_DEBUG_SEVERITY_HIGH, -1,
                             message);
    std::string out = testing::internal::GetCapturedStderr();
    size_t first = out.find(message);
    ASSERT_NE(first, std::string::npos) << out;
    EXPECT_EQ(out.find(message, first + 1), std::string::npos) << "printed more than once:\n" << out;
    EXPECT_EQ(GLErrorCount(), 18);
    ResetGLErrorCount();
}

TEST(GLXtras, GLErrorsAreCountedAndPrinted) {
    ASSERT_TRUE(CleanCoreContext());
    testing::internal::CaptureStderr();
    glEnable(0xFFFF);  // GL_INVALID_ENUM
    int printed = PrintGLErrors("test");
    std::string out = testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed, 1);
    EXPECT_GE(GLErrorCount(), 1);
    EXPECT_NE(out.find("GL_INVALID_ENUM"), std::string::npos) << out;
    ResetGLErrorCount();
    EXPECT_EQ(PrintGLErrors(), 0);
}

TEST(GLObjects, MoveTransfersOwnershipAndDestructionDeletes) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    GLuint id = 0;
    {
        Buffer a;
        float data[4] = {1, 2, 3, 4};
        a.Create(GL_ARRAY_BUFFER, data, sizeof(data));
        id = a;
        ASSERT_TRUE(glIsBuffer(id));
        Buffer b = std::move(a);
        EXPECT_EQ(a.Id(), 0u);  // the moved-from handle no longer owns it
        EXPECT_EQ(b.Id(), id);
        EXPECT_TRUE(glIsBuffer(id));
    }
    EXPECT_FALSE(glIsBuffer(id)) << "destroying the owner did not delete the buffer";
    static_assert(!std::is_copy_constructible_v<Buffer>, "copies would delete twice");
    static_assert(!std::is_copy_constructible_v<Program>, "copies would delete twice");
}

}  // namespace
}  // namespace abinitio::test

// The desktop-to-ES shader rewrite (ShaderES.h) that the browser build applies to every shader.
#include <gtest/gtest.h>

#include <algorithm>

#include "abinitio/ShaderES.h"

using namespace abinitio;

namespace {

// The rewritten text after the version and precision lines (they end at the last "usampler2D;\n").
std::string Body(const ESShader &es) {
    size_t at = es.code.find("usampler2D;\n");
    return at == std::string::npos ? es.code : es.code.substr(at + 12);
}

}  // namespace

TEST(ShaderES, VersionLineFirstWithPrecisions) {
    ESShader es = ShaderToES("\n    #version 410 core\n    out vec4 c;\n    void main() { c = vec4(1.0); }\n",
                             ShaderStage::Fragment);
    EXPECT_EQ(es.code.rfind("#version 300 es\nprecision highp float;", 0), 0u) << es.code;
    EXPECT_EQ(es.code.find("410"), std::string::npos);
    EXPECT_NE(es.code.find("precision highp sampler3D;"), std::string::npos);
    EXPECT_TRUE(es.error.empty());
}

TEST(ShaderES, TextWithoutVersionGetsOne) {
    ESShader es = ShaderToES("void main() {}\n", ShaderStage::Vertex);
    EXPECT_EQ(es.code.rfind("#version 300 es\n", 0), 0u);
    EXPECT_EQ(Body(es), "void main() {}\n");
}

TEST(ShaderES, NoLocationOnVaryingsOnly) {
    const char *vs =
        "#version 410 core\nlayout(location = 0) in vec3 point;\nlayout (location=1) out vec2 uv;\n"
        "layout(location = 2) flat out int id;\n";
    std::string body = Body(ShaderToES(vs, ShaderStage::Vertex));
    EXPECT_NE(body.find("layout(location = 0) in vec3 point;"), std::string::npos) << body;  // an attribute
    EXPECT_EQ(body.find("location=1"), std::string::npos) << body;
    EXPECT_EQ(body.find("location = 2"), std::string::npos) << body;
    EXPECT_NE(body.find("flat out int id;"), std::string::npos) << body;
    const char *fs =
        "#version 410 core\nlayout(location = 1) in vec2 uv;\nlayout(location = 0) out vec4 color;\n";
    body = Body(ShaderToES(fs, ShaderStage::Fragment));
    EXPECT_EQ(body.find("location = 1"), std::string::npos) << body;
    EXPECT_NE(body.find("layout(location = 0) out vec4 color;"), std::string::npos) << body;  // an output
}

TEST(ShaderES, UniformInitializersBecomeDefaults) {
    const char *fs =
        "#version 410 core\n"
        "uniform vec3 lightVec = vec3(1, .5, -1);   // a comment, = 3\n"
        "uniform bool colorful = true, lit;\n"
        "uniform float tileSize = 4, uvOffset = 0;\n"
        "uniform mat4 textureTransform = mat4(1);\n"
        "uniform vec3 faceColor = vec3(1);\n"
        "uniform sampler2D t;\n"
        "uniform Block { vec4 x; } b;\n";
    ESShader es = ShaderToES(fs, ShaderStage::Fragment);
    EXPECT_TRUE(es.error.empty()) << es.error;
    std::string body = Body(es);
    EXPECT_NE(body.find("uniform vec3 lightVec;"), std::string::npos) << body;
    EXPECT_NE(body.find("uniform bool colorful, lit;"), std::string::npos) << body;
    EXPECT_NE(body.find("uniform float tileSize, uvOffset;"), std::string::npos) << body;
    EXPECT_NE(body.find("uniform sampler2D t;"), std::string::npos) << body;
    EXPECT_NE(body.find("// a comment, = 3"), std::string::npos) << body;  // comments are left alone
    ASSERT_EQ(es.defaults.size(), 6u);
    EXPECT_EQ(es.defaults[0].name, "lightVec");
    EXPECT_EQ(es.defaults[0].values, (std::vector<float>{1, .5f, -1}));
    EXPECT_EQ(es.defaults[1].values, std::vector<float>{1});  // true
    EXPECT_EQ(es.defaults[2].values, std::vector<float>{4});
    EXPECT_EQ(es.defaults[3].values, std::vector<float>{0});
    std::vector<float> identity(16, 0.f);
    for (int i = 0; i < 4; i++) identity[size_t(i * 5)] = 1;
    EXPECT_EQ(es.defaults[4].values, identity);                       // mat4(1): the diagonal
    EXPECT_EQ(es.defaults[5].values, (std::vector<float>{1, 1, 1}));  // vec3(1): splat
    // the lines after #version are kept, one for one, so a compile error's line is easy to find
    EXPECT_EQ(std::count(body.begin(), body.end(), '\n'), 7);
}

// uint and uvecN defaults are set with glUniformNuiv: ES refuses the iv forms for unsigned uniforms.
TEST(ShaderES, EachUniformTypeIsSetByItsOwnFamily) {
    EXPECT_EQ(UniformKindOf("float"), UniformKind::Float);
    EXPECT_EQ(UniformKindOf("vec3"), UniformKind::Float);
    EXPECT_EQ(UniformKindOf("int"), UniformKind::Int);
    EXPECT_EQ(UniformKindOf("ivec2"), UniformKind::Int);
    EXPECT_EQ(UniformKindOf("bool"), UniformKind::Int);
    EXPECT_EQ(UniformKindOf("bvec4"), UniformKind::Int);
    EXPECT_EQ(UniformKindOf("uint"), UniformKind::Uint);
    EXPECT_EQ(UniformKindOf("uvec2"), UniformKind::Uint);
    EXPECT_EQ(UniformKindOf("uvec4"), UniformKind::Uint);
    EXPECT_EQ(UniformKindOf("mat3"), UniformKind::Matrix);
    EXPECT_EQ(UniformKindOf("sampler2D"), UniformKind::None);
    ESShader es =
        ShaderToES("#version 410 core\nuniform uvec2 cells = uvec2(3u, 4u);\n", ShaderStage::Fragment);
    EXPECT_TRUE(es.error.empty()) << es.error;
    ASSERT_EQ(es.defaults.size(), 1u);
    EXPECT_EQ(es.defaults[0].type, "uvec2");
    EXPECT_EQ(es.defaults[0].values, (std::vector<float>{3, 4}));
}

TEST(ShaderES, InitializerThatIsNotALiteralIsAnError) {
    ESShader es = ShaderToES("#version 410 core\nuniform float a = 2 * 3;\n", ShaderStage::Fragment);
    EXPECT_NE(es.error.find("uniform float a"), std::string::npos) << es.error;
    EXPECT_TRUE(es.defaults.empty());
}

TEST(ShaderES, IntegerLiteralsInFloatContextBecomeFloats) {
    const char *vs =
        "#version 410 core\n"
        "uniform vec2 viewport; uniform int mode; const int N = 3; float a[3];\n"
        "void main() {\n"
        "    vec2 p = 2 * viewport / 4 - 1;\n"
        "    for (int i = 0; i < N - 1; i++) a[i + 1] = max(0, p.x);\n"
        "    ivec2 q = ivec2(3, 4); int k = 2;\n"
        "    if (mode == 1 || k % 2 == 0 || q.x > 2 || int(p.x) * 2 > 3) p = vec2(0);\n"
        "    vec4 t = texelFetch(s, q, 0) + vec4(1.5, 1e3, 2u, 7);\n"
        "}\n";
    std::string body = Body(ShaderToES(vs, ShaderStage::Vertex));
    EXPECT_NE(body.find("vec2 p = 2.0 * viewport / 4.0 - 1.0;"), std::string::npos) << body;
    EXPECT_NE(body.find("for (int i = 0; i < N - 1; i++) a[i + 1] = max(0.0, p.x);"), std::string::npos)
        << body;
    EXPECT_NE(body.find("const int N = 3; float a[3];"), std::string::npos) << body;
    EXPECT_NE(body.find("ivec2 q = ivec2(3, 4); int k = 2;"), std::string::npos) << body;
    EXPECT_NE(body.find("if (mode == 1 || k % 2 == 0 || q.x > 2 || int(p.x) * 2 > 3) p = vec2(0.0);"),
              std::string::npos)
        << body;
    EXPECT_NE(body.find("texelFetch(s, q, 0) + vec4(1.5, 1e3, 2u, 7.0);"), std::string::npos) << body;
}

TEST(ShaderES, NoperspectiveGoesAndPreprocessorLinesStay) {
    std::string body =
        Body(ShaderToES("#version 410 core\n#define N 4\nnoperspective out vec2 uv;\n", ShaderStage::Vertex));
    EXPECT_NE(body.find("#define N 4\n"), std::string::npos) << body;
    EXPECT_EQ(body.find("noperspective"), std::string::npos) << body;
    EXPECT_NE(body.find(" out vec2 uv;"), std::string::npos) << body;
}

TEST(ShaderES, ComponentCounts) {
    EXPECT_EQ(ComponentCount("float"), 1);
    EXPECT_EQ(ComponentCount("bool"), 1);
    EXPECT_EQ(ComponentCount("ivec3"), 3);
    EXPECT_EQ(ComponentCount("mat3"), 9);
    EXPECT_EQ(ComponentCount("sampler2D"), 0);
}

TEST(ShaderES, IntegerGroupsStayIntegers) {
    std::string body =
        Body(ShaderToES("#version 410 core\nvoid main() {\n"
                        "    vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);\n"
                        "    vec2 q = (p + 1) * 2;\n}\n",
                        ShaderStage::Vertex));
    EXPECT_NE(body.find("vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);"), std::string::npos)
        << body;
    EXPECT_NE(body.find("vec2 q = (p + 1.0) * 2.0;"), std::string::npos) << body;
}

TEST(ShaderES, StructFieldsAndParametersKeepTheirIntegers) {
    std::string body =
        Body(ShaderToES("#version 410 core\nstruct Hit { float t; vec3 p, n; int sphere, wall; };\n"
                        "bool IsGlass(int s, float k) { return s == 1; }\n"
                        "void main() { Hit h = Hit(1, vec3(0), vec3(0), -1, 2); IsGlass(2, 3); }\n",
                        ShaderStage::Fragment));
    EXPECT_NE(body.find("Hit(1.0, vec3(0.0), vec3(0.0), -1, 2)"), std::string::npos) << body;
    EXPECT_NE(body.find("IsGlass(2, 3.0)"), std::string::npos) << body;
}

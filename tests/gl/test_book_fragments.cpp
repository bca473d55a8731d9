// The book's own code fragments, as printed (types, names and argument orders), compile against
// the library after `using namespace abinitio;` and do what the text says. Chapters 2-11 are in
// tests/book/ (through the book's headers, without a namespace).
#include <gtest/gtest.h>

#include "Harness.h"
#include "abinitio/GLObjects.h"

using namespace abinitio;

namespace {

// Sec. 12.5: the texture transform, and sending it as the book does.
TEST(BookFragments, TextureTransformUniform) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    const char *v =
        "#version 410 core\nin vec2 uv;\nuniform mat4 textureTransform = mat4(1);\nout vec2 vUv;\n"
        "void main() { vUv = (textureTransform*vec4(uv, 0, 1)).xy; gl_Position = vec4(uv, 0, 1); }\n";
    const char *p =
        "#version 410 core\nin vec2 vUv;\nout vec4 pColor;\nvoid main() { pColor = vec4(vUv, 0, 1); }\n";
    Program program(LinkProgramViaCode(&v, &p));
    ASSERT_TRUE(program);
    float dx = .1f, dy = .2f, s = 2;
    mat4 t = Translate(dx, dy, 0) * Scale(s);
    EXPECT_TRUE(SetUniform(program, "textureTransform", t));
    vec4 uv = t * vec4(.5f, .5f, 0, 1);
    EXPECT_NEAR(uv.x, 1.1f, 1e-5);
    EXPECT_NEAR(uv.y, 1.2f, 1e-5);
}

}  // namespace

// GLObjects: every handle type makes its own GL object with Create() and deletes the one it held.
#include <string>

#include "../Harness.h"
#include "abinitio/GLObjects.h"

namespace abinitio::test {
namespace {

// Each handle type makes its own object with Create() and deletes it when replaced.
TEST(GLObjects, EachHandleCreatesItsObject) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    Texture texture;
    texture.Create();
    ASSERT_NE(texture.Id(), 0u);
    glBindTexture(GL_TEXTURE_2D, texture);
    GLuint first = texture.Id();
    EXPECT_TRUE(glIsTexture(first));
    texture.Create();
    EXPECT_FALSE(glIsTexture(first) && first != texture.Id()) << "the replaced texture was not deleted";
    glBindTexture(GL_TEXTURE_2D, 0);
    Program p;
    p.Create();
    EXPECT_TRUE(glIsProgram(p));
    Buffer b;
    b.Create();
    Framebuffer f;
    f.Create();
    Renderbuffer r;
    r.Create();
    Query q;
    q.Create();
    Sampler s;
    s.Create();
    for (GLuint id : {b.Id(), f.Id(), r.Id(), q.Id(), s.Id()}) EXPECT_NE(id, 0u);
    EXPECT_TRUE(glIsSampler(s));  // samplers exist from glGenSamplers on
}

}  // namespace
}  // namespace abinitio::test

// GL tests' entry point: prints the renderer the pictures come from, or skips every test with
// the reason when this machine has no usable headless OpenGL.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "abinitio/Headless.h"

namespace {

class HeadlessGL : public testing::Environment {
public:
    void SetUp() override {
        std::string error;
        if (!abinitio::MakeHeadlessContextCurrent(abinitio::Profile::Core, &error))
            GTEST_SKIP() << "no headless OpenGL: " << error;
        std::printf("GL_RENDERER: %s\nGL_VERSION: %s\n", (const char *)glGetString(GL_RENDERER),
                    (const char *)glGetString(GL_VERSION));
    }
};

}  // namespace

int main(int argc, char **argv) {
    testing::InitGoogleTest(&argc, argv);
    testing::AddGlobalTestEnvironment(new HeadlessGL);
    return RUN_ALL_TESTS();
}

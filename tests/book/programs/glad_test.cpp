// glad.h (sec. 2.2) is a shim over libepoxy: the book's gladLoadGLLoader((GLADloadproc)
// glfwGetProcAddress) and gladLoadGL() succeed with a current context and answer 0, without
// crashing, when there is none; GLFW's default context is the compatibility profile that the
// book's #version 130 shaders and GL_QUADS need.
#include "glad.h"  // as the book orders them: glad.h first, then GLFW

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "Xvfb.h"
#include "glfw3.h"  // the book's other spelling of GLFW's header

namespace abinitio::test {
namespace {

TEST(BookPrograms, GladLoadsWithACurrentContextOnly) {
    if (!OnPath("Xvfb"))
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb), so no window can be made";
    Xvfb server;
    ASSERT_TRUE(server.Start()) << "cannot start Xvfb";
    setenv("DISPLAY", server.display.c_str(), 1);
    EXPECT_EQ(gladLoadGLLoader((GLADloadproc)glfwGetProcAddress), 0) << "before glfwInit";
    EXPECT_EQ(gladLoadGL(), 0) << "before glfwInit";
    ASSERT_TRUE(glfwInit());
    EXPECT_EQ(gladLoadGLLoader((GLADloadproc)glfwGetProcAddress), 0) << "no context yet";
    EXPECT_EQ(gladLoadGL(), 0) << "no context yet";
    EXPECT_EQ(gladLoadGLLoader(nullptr), 0);

    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow *w = glfwCreateWindow(64, 64, "glad", NULL, NULL);  // the book's default hints otherwise
    ASSERT_NE(w, nullptr);
    glfwMakeContextCurrent(w);
    EXPECT_EQ(gladLoadGLLoader((GLADloadproc)glfwGetProcAddress), 1);
    EXPECT_EQ(gladLoadGL(), 1);
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor >= 32) glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    std::string version = (const char *)glGetString(GL_VERSION);
    EXPECT_GE(major * 10 + minor, 30) << version << ": the book's #version 130 shaders need GL 3.0";
    EXPECT_FALSE(profile & GL_CONTEXT_CORE_PROFILE_BIT)
        << version << ": GL_QUADS needs a compatibility context";

    glfwMakeContextCurrent(NULL);
    EXPECT_EQ(gladLoadGL(), 0) << "the context was released";
    glfwDestroyWindow(w);
    glfwTerminate();
    unsetenv("DISPLAY");
}

}  // namespace
}  // namespace abinitio::test

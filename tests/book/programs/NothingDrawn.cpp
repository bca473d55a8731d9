// The programs test's negative control: a window like ClearScreen's ("Clear", 300x300) that is
// shown and swapped but never drawn into, so a check that passes it would pass anything.
#include <glad.h>
#include <glfw3.h>

// Shows the window and swaps undrawn frames until the window is closed.
int main() {
    if (!glfwInit()) return 1;
    GLFWwindow *w = glfwCreateWindow(300, 300, "Clear", nullptr, nullptr);
    if (!w) return 1;
    glfwMakeContextCurrent(w);
    while (!glfwWindowShouldClose(w)) {
        glfwSwapBuffers(w);
        glfwWaitEventsTimeout(0.05);
    }
    glfwTerminate();
}

// @FILE@: draw a triangle via GLSL and a vertex buffer (the book's ColorfulTriangle.cpp, sec. 4.3),
// the program the book's early chapters grow from: its own main(), a GLFW window, glad.h, GLXtras.h.
// Differences from the printed listing: a 4.1 core-profile context (as macOS requires) and so a
// vertex array object; and `@PROJECT@ --screenshot FILE.png` draws one frame, saves it and quits
// (the test uses it).

#include <glad.h>
#include <GLFW/glfw3.h>
#include <stdio.h>
#include <string.h>

#include "GLXtras.h"
#include "abinitio/Image.h"

// GPU identifiers
GLuint vBuffer = 0, vArray = 0;
GLuint program = 0;

// a triangle (3 2D locations, 3 RGB colors)
vec2 points[] = {{-.45f, -.45f}, {.1f, .45f}, {.75f, 0}};
vec3 colors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

const char *vertexShader = R"(
    #version 150
    in vec2 point;
    in vec3 color;
    out vec4 vColor;
    void main() {
        gl_Position = vec4(point, 0, 1);
        vColor = vec4(color, 1);
    }
)";

const char *pixelShader = R"(
    #version 150
    in vec4 vColor;
    out vec4 pColor;
    void main() {
        pColor = vColor;
    }
)";

void InitVertexBuffer() {
    // the core profile keeps vertex-attribute settings in a vertex array object
    glGenVertexArrays(1, &vArray);
    glBindVertexArray(vArray);
    // make GPU buffer for points & colors, set it active buffer
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    // allocate buffer memory to hold points and colors
    int sPnts = sizeof(points), sCols = sizeof(colors);
    glBufferData(GL_ARRAY_BUFFER, sPnts + sCols, NULL, GL_STATIC_DRAW);
    // load data to the GPU
    glBufferSubData(GL_ARRAY_BUFFER, 0, sPnts, points);
    glBufferSubData(GL_ARRAY_BUFFER, sPnts, sCols, colors);
}

void Display() {
    glClearColor(1, 1, 1, 1);  // clear screen
    glClear(GL_COLOR_BUFFER_BIT);
    // access GPU vertex buffer
    glUseProgram(program);
    glBindVertexArray(vArray);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    // connect vertex buffer to position input of vertex shader
    VertexAttribPointer(program, "point", 2, 0, (void *)0);
    // connect color in vertex buffer to input vertex buffer
    VertexAttribPointer(program, "color", 3, 0, (void *)sizeof(points));
    // render three vertices as a triangle
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFlush();
}

// Saves the framebuffer (just drawn, not yet swapped) as a PNG; false if it cannot be written.
bool SaveScreenshot(GLFWwindow *w, const char *file) {
    int width, height;
    glfwGetFramebufferSize(w, &width, &height);
    abinitio::Image image(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    std::string error;
    if (!abinitio::WritePNG(file, image, &error)) fprintf(stderr, "%s\n", error.c_str());
    return error.empty();
}

int main(int argc, char **argv) {
    const char *screenshot = argc == 3 && !strcmp(argv[1], "--screenshot") ? argv[2] : NULL;
    if (!glfwInit())
        return 1;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
    GLFWwindow *w = glfwCreateWindow(600, 600, "@PROJECT@", NULL, NULL);
    if (!w) {
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(w);
    gladLoadGLLoader((GLADloadproc)glfwGetProcAddress);
    printf("GL version: %s\n", glGetString(GL_VERSION));
    PrintGLErrors();
    program = LinkProgramViaCode(&vertexShader, &pixelShader);
    if (!program)
        return 1;
    InitVertexBuffer();
    glfwSwapInterval(1);
    if (screenshot) {
        Display();
        bool saved = SaveScreenshot(w, screenshot);
        glfwDestroyWindow(w);
        glfwTerminate();
        return saved ? 0 : 1;
    }
    while (!glfwWindowShouldClose(w)) {
        Display();
        glfwSwapBuffers(w);
        glfwPollEvents();
    }
    // unbind vertex buffer, free GPU memory
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &vBuffer);
    glDeleteVertexArrays(1, &vArray);
    glfwDestroyWindow(w);
    glfwTerminate();
}

// The book's complete program of sec. 4.3 "A Colorful Triangle", as printed (ColorfulTriangle.cpp):
// red, green and blue corners interpolated across a triangle on a white 600x600 window, in an event
// loop that ends when the window is closed. Only OCR damage is mended (stray spaces inside tokens,
// R"( and )"); the code is the book's.

// ColorfulTriangle.cpp: draw triangle via GLSL and vertex buffer

#include <glad.h>
#include <GLFW/glfw3.h>
#include <stdio.h>
#include "GLXtras.h"

// GPU identifiers
GLuint vBuffer = 0;
GLuint program = 0;

// a triangle (3 2D locations, 3 RGB colors)
vec2 points[] = {  {-.45f, -.45f}, {.1f, .45f}, {.75f, 0}  };
vec3 colors[] = {  {1, 0, 0}, {0, 1, 0}, {0, 0, 1}  };   // change #1

const char *vertexShader = R"(
    #version 150
    in vec2 point;
    in vec3 color;                             // change #2
    out vec4 vColor;
    void main() {
        gl_Position = vec4(point, 0, 1);
        vColor = vec4(color, 1);
    }
)";

const char *pixelShader = R"(
    #version 150
    in vec4 vColor;
    out vec4 pColor;                                // change #3
    void main() {
        pColor = vColor;                           // change #4
    }
)";

void InitVertexBuffer() {
    // make GPU buffer for points & colors, set it active buffer
    glGenBuffers(1, &vBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    // allocate buffer memory to hold points and colors
    int sPnts = sizeof(points), sCols = sizeof(colors);
    glBufferData(GL_ARRAY_BUFFER, sPnts+sCols, NULL, GL_STATIC_DRAW);
    // load data to the GPU
    glBufferSubData(GL_ARRAY_BUFFER, 0, sPnts, points);
        // start at start of buffer, for length of points array
    glBufferSubData(GL_ARRAY_BUFFER, sPnts, sCols, colors);
        // start at end of points array, for length of colors
}

void Display() {
    glClearColor(1, 1, 1, 1);                   // clear screen
    glClear(GL_COLOR_BUFFER_BIT);               // change #5
    // access GPU vertex buffer
    glUseProgram(program);
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);
    // connect vertex buffer to position input of vertex shader
    VertexAttribPointer(program, "point", 2, 0, (void *) 0);
    // connect color in vertex buffer to input vertex buffer
    VertexAttribPointer(program, "color", 3, 0, (void *) sizeof(points));
    // render three vertices as a triangle
    glDrawArrays(GL_TRIANGLES, 0, 3);             // change #6
    glFlush();
}

int main() {
    if (!glfwInit())
        return 1;
    GLFWwindow *w = glfwCreateWindow(600, 600, "Triangle", NULL, NULL);
    if (!w) {
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(w);
    gladLoadGLLoader((GLADloadproc) glfwGetProcAddress);
    printf("GL version: %s\n", glGetString(GL_VERSION));
    PrintGLErrors();
    program = LinkProgramViaCode(&vertexShader, &pixelShader);
    if (!program)
        return 0;
    InitVertexBuffer();
    glfwSwapInterval(1);
    while (!glfwWindowShouldClose(w)) {
        Display();
        glfwSwapBuffers(w);
        glfwPollEvents();
    }
   // unbind vertex buffer, free GPU memory
   glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &vBuffer);
    glfwDestroyWindow(w);
    glfwTerminate();
}

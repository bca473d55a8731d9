// The book's second program, sec. 2.3 "Example: Clearing the Screen (version 2)", as printed
// (2-ClearScreen-v2.cpp): the same green square through shaders (#version 130, GL_QUADS), a vertex
// buffer and the GLXtras.h conveniences, in an event loop that ends on Esc or when the window is
// closed. Only OCR damage is mended (stray spaces inside tokens, R"( and )"); the code is the book's.

// 2-ClearScreen-v2.cpp - use OpenGL shader architecture

#include <glad.h>                           // GL headers
#include <glfw3.h>                          // GL toolkit
#include <stdio.h>                          // getchar, printf, etc.
#include "GLXtras.h"                        // convenience routines

GLuint vBuffer = 0;                         // GPU buf ID, valid if > 0
GLuint program = 0;                         // shader ID, valid if > 0

// a multi-line shader may be given as a Raw string literal (C++11)
// alternatively, lines may be continued by ending with \n\

// vertex shader: operations before the rasterizer
const char *vertexShader = R"(
    #version 130
    in vec2 point;                           // 2D pt from GPU memory
    void main() {
        // REQUIREMENT 1A) transform vertex:
        gl_Position = vec4(point, 0, 1);     // (built-in) output var
    }
)";

// pixel shader: operations after the rasterizer
const char *pixelShader = R"(
    #version 130
    out vec4 pColor;
    void main() {
        // REQUIREMENT 1B) shade pixel:
        pColor = vec4(0, 1, 0, 1);           // r, g, b, alpha
    }
)";

void InitVertexBuffer() {
    // REQUIREMENT 3A) create GPU buffer, copy 4 vertices
    float pts[][2] = {{-1, -1},{-1,1},{1,1},{1, -1}};  // square 'object'
    glGenBuffers(1, &vBuffer);              // ID for GPU buffer
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);   // make it active
    glBufferData(GL_ARRAY_BUFFER, sizeof(pts), pts, GL_STATIC_DRAW);
}

void Display() {
    glUseProgram(program);               // set local shader
    glBindBuffer(GL_ARRAY_BUFFER, vBuffer);   // activate vertex buffer
    // REQUIREMENT 3B) set vertex feeder
    VertexAttribPointer(program, "point", 2, 0, (void *) 0);
    glDrawArrays(GL_QUADS, 0, 4);            // draw entire window
    glFlush();                              // complete all GL ops
}

void Keyboard(GLFWwindow *w, int key, int scancode, int action, int mods) {
    // test for exit
    if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS)
        glfwSetWindowShouldClose(w, GLFW_TRUE);
}

void GlfwError(int id, const char *reason) {
    printf("GLFW error %i: %s\n", id, reason);
}

void APIENTRY GlslError(GLenum source, GLenum type, GLuint id,
    GLenum severity, GLsizei len, const GLchar *msg, const void *data) {
         printf("GLSL Error: %s\n", msg);
}

int AppError(const char *msg) {
    glfwTerminate();
    printf("Error: %s\n", msg);
    return 1;
}

int main() {                        // application entry
    glfwSetErrorCallback(GlfwError);        // init GL toolkit
    if (!glfwInit())
        return 1;
    // create named window of given size
    GLFWwindow *w = glfwCreateWindow(300, 300, "Clear", NULL, NULL);
    if (!w)
        return AppError("can't open window");
    glfwMakeContextCurrent(w);
    // set OpenGL extensions
    gladLoadGLLoader((GLADloadproc) glfwGetProcAddress);

    glDebugMessageCallback(GlslError, NULL);  // *** only for OpenGLv4.3+
    // REQUIREMENT 2) build shader program
    if (!(program = LinkProgramViaCode(&vertexShader, &pixelShader)))
        return AppError("can't link shader program");
    InitVertexBuffer();                 // set GPU vertex memory
    glfwSetKeyCallback(w, Keyboard);        // establish callback
    glfwSwapInterval(1);                // prevent frame backlog
    // event loop
   while (!glfwWindowShouldClose(w)) {
        Display();
        if (PrintGLErrors())                 // runtime GL error test
            getchar();                       // if error, pause
        glfwSwapBuffers(w);                  // swap double-buffered
        glfwPollEvents();
    }
    glfwDestroyWindow(w);
    glfwTerminate();
}

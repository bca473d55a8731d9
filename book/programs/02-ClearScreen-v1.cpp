// The book's first program, sec. 2.2 "Example: Clearing the Screen (version 1)", as printed
// (1-Demo-ClearScreen-v1.cpp): OpenGL 1, a green quad over the whole 300x300 window, then a wait
// for a keystroke. Only OCR damage is mended (stray spaces inside tokens); the code is the book's.

// 1-Demo-ClearScreen-v1.cpp - OpenGL v1

#include "glad.h"        // GL definitions - must precede glfw3.h
#include <GLFW/glfw3.h>   // application toolkit w access to window mgr
#include <stdio.h>       // for getchar

int main() {
    // initialize toolkit, create window
    glfwInit();
    GLFWwindow *w = glfwCreateWindow(300, 300, "Clear", NULL, NULL);
    // establish GL context for this window
    glfwMakeContextCurrent(w);
    // establish GL subroutine pointers
    gladLoadGLLoader((GLADloadproc) glfwGetProcAddress);
    glColor3d(0, 1, 0);   // define a vertex 'attribute' (ie, green)
    glBegin(GL_QUADS);   // define a square object
    glVertex2d(-1, -1);
    glVertex2d(-1, 1);
    glVertex2d(1, 1);
    glVertex2d(1, -1);
    glEnd();
    glFlush();         // complete all GL operations
    glfwSwapBuffers(w);   // swap double-buffered frame
    getchar();         // wait for user keystroke to exit
}

// glfw3.h: the book writes both <glfw3.h> and <GLFW/glfw3.h>; this makes the first work too.
// GLFW adds no GL header of its own: glad.h (libepoxy) provides GL.
#pragma once
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>

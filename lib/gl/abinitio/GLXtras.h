// GLXtras.h: the book's GLSL conveniences (sec. 2.3): compile and link shaders with clear errors,
// set uniforms and vertex attributes by name (locations cached, misspellings reported once),
// report GL errors. Include this (it brings in epoxy) before anything else that includes GL.
#pragma once
#include <epoxy/gl.h>

#include <string>

#include "abinitio/VecMat.h"

namespace abinitio {

// Compiles one shader; on failure prints the stage, line and source line, and returns 0.
GLuint CompileShaderViaCode(const char **code, GLint type);
GLuint CompileShaderViaCode(const char *code, GLint type);
// Compiles a shader read from a file; 0 (with a message naming the file) if unreadable or invalid.
GLuint CompileShaderViaFile(const char *filename, GLint type);

// Links compiled shaders (any of tcs, tes, gs may be 0); returns 0 and prints the log if linking fails.
GLuint LinkProgram(GLuint vs, GLuint ps);
GLuint LinkProgram(GLuint vs, GLuint tcs, GLuint tes, GLuint gs, GLuint ps);
// Compiles and links vertex and pixel shader code; returns 0 on any failure.
GLuint LinkProgramViaCode(const char **vertexCode, const char **pixelCode);
// The 5-stage form; tessellation control/evaluation and geometry code may each be null.
GLuint LinkProgramViaCode(const char **vertexCode, const char **tessControlCode, const char **tessEvalCode,
                          const char **geometryCode, const char **pixelCode);
GLuint LinkProgramViaFile(const char *vertexFile, const char *pixelFile);
// Deletes a program and forgets its cached locations.
void DeleteProgram(GLuint program);
// Deletes a shader and forgets the uniforms' initial values kept for it (ES), so that a shader
// given its id later does not inherit them.
void DeleteShader(GLuint shader);

// Where compile and link errors go (default: stderr). The last message is also kept.
void SetShaderErrorHandler(void (*handler)(const std::string &message));
const std::string &LastShaderError();

// Location of a uniform or attribute, looked up once per program; -1 if the program lacks it
// (reported once per program and name, not every frame).
GLint UniformLocation(GLuint program, const char *name);
GLint AttributeLocation(GLuint program, const char *name);

// Uniform setters; each returns false if the program has no such uniform.
bool SetUniform(GLuint program, const char *name, int i);
bool SetUniform(GLuint program, const char *name, GLuint i);
bool SetUniform(GLuint program, const char *name, bool b);
bool SetUniform(GLuint program, const char *name, float f);
bool SetUniform(GLuint program, const char *name, double f);
bool SetUniform(GLuint program, const char *name, vec2 v);
bool SetUniform(GLuint program, const char *name, vec3 v);
bool SetUniform(GLuint program, const char *name, vec4 v);
bool SetUniform(GLuint program, const char *name, int2 v);
// Matrices are row-major in C++; they are transposed on upload so GLSL sees the same matrix.
bool SetUniform(GLuint program, const char *name, const mat3 &m);
bool SetUniform(GLuint program, const char *name, const mat4 &m);
// Array forms: count elements of 1..4 floats or ints, or count matrices.
bool SetUniform1v(GLuint program, const char *name, int count, const float *v);
bool SetUniform1v(GLuint program, const char *name, int count, const int *v);
bool SetUniform2v(GLuint program, const char *name, int count, const float *v);
bool SetUniform3v(GLuint program, const char *name, int count, const float *v);
bool SetUniform4v(GLuint program, const char *name, int count, const float *v);
bool SetUniformv(GLuint program, const char *name, int count, const float *v);
bool SetUniform(GLuint program, const char *name, int count, const mat4 *m);
// Uploads count points transformed by m (w = 1), e.g. lights into eye space.
bool SetUniform3v(GLuint program, const char *name, int count, const float *points, const mat4 &m);

// Enables and points a float attribute of the bound GL_ARRAY_BUFFER (and bound VAO) at offset;
// returns its location, or -1 (reported once) if the program lacks it.
GLint VertexAttribPointer(GLuint program, const char *name, GLint ncomponents, GLsizei stride,
                          const void *offset);
GLint VertexAttribPointer(GLuint program, const char *name, GLint ncomponents, GLsizei stride, size_t offset);

// Drains glGetError, prints each error (with title) and returns how many there were.
int PrintGLErrors(const char *title = nullptr);

// Installs the GL debug-message callback (GL 4.3 or KHR_debug); errors are printed and counted.
void EnableDebugOutput();
// Whether the current context is OpenGL ES (WebGL2 in the browser build), whose shaders are rewritten.
bool ContextIsES();
// Number of GL errors seen by the debug callback or PrintGLErrors since the last reset.
int GLErrorCount();
void ResetGLErrorCount();

// The GL's description of itself: vendor, renderer, versions, profile and the limits demos need.
std::string GLInfoText();

}  // namespace abinitio

// epoxy/gl.h for the browser build: OpenGL ES 3.0 (WebGL2) through emscripten's headers, and the
// desktop names the library and demos use, each mapped to its ES equivalent or made harmless.
// Only web/ puts this folder on the include path; the desktop build uses libepoxy itself.
#pragma once
#include <GLES3/gl3.h>

#include <cstring>

// --- desktop enums that ES 3.0 lacks (values from the desktop headers) ---
#define GL_MULTISAMPLE 0x809D
#define GL_LINE_SMOOTH 0x0B20
#define GL_POLYGON_SMOOTH 0x0B41
#define GL_PROGRAM_POINT_SIZE 0x8642
#define GL_TEXTURE_CUBE_MAP_SEAMLESS 0x884F
#define GL_PRIMITIVE_RESTART 0x8F9D
#define GL_CLIP_DISTANCE0 0x3000
#define GL_POINT 0x1B00
#define GL_LINE 0x1B01
#define GL_FILL 0x1B02
#define GL_POLYGON_OFFSET_LINE 0x2A02
#define GL_READ_ONLY 0x88B8
#define GL_WRITE_ONLY 0x88B9
#define GL_READ_WRITE 0x88BA
#define GL_TESS_CONTROL_SHADER 0x8E88
#define GL_TESS_EVALUATION_SHADER 0x8E87
#define GL_GEOMETRY_SHADER 0x8DD9
#define GL_PATCHES 0x000E
#define GL_PATCH_VERTICES 0x8E72
#define GL_MAX_TESS_GEN_LEVEL 0x8E7E
#define GL_MAX_PATCH_VERTICES 0x8E7D
#define GL_MAX_GEOMETRY_OUTPUT_VERTICES 0x8DE0
#define GL_LINES_ADJACENCY 0x000A
#define GL_TRIANGLES_ADJACENCY 0x000C
#define GL_CLAMP_TO_BORDER 0x812D
#define GL_TEXTURE_BORDER_COLOR 0x1004
#define GL_TEXTURE_2D_MULTISAMPLE 0x9100
#define GL_BGRA 0x80E1
#define GL_BGR 0x80E0
#define GL_DOUBLE 0x140A
#define GL_TEXTURE_MAX_ANISOTROPY 0x84FE
#define GL_MAX_TEXTURE_MAX_ANISOTROPY 0x84FF
#define GL_DEBUG_OUTPUT 0x92E0
#define GL_DEBUG_OUTPUT_SYNCHRONOUS 0x8242
#define GL_DEBUG_TYPE_ERROR 0x824C
#define GL_DEBUG_SEVERITY_HIGH 0x9146
#define GL_DEBUG_SEVERITY_MEDIUM 0x9147
#define GL_DEBUG_SEVERITY_LOW 0x9148
#define GL_DEBUG_SEVERITY_NOTIFICATION 0x826B
#define GL_CONTEXT_PROFILE_MASK 0x9126
#define GL_CONTEXT_CORE_PROFILE_BIT 0x00000001
#define GL_CONTEXT_COMPATIBILITY_PROFILE_BIT 0x00000002
#define GL_CONTEXT_FLAGS 0x821E
#define GL_MAX_SAMPLES_EXT 0x8D57
#define GL_LINE_WIDTH_RANGE 0x0B22
#define GL_ALIASED_LINE_WIDTH_RANGE 0x846E
#define GL_POINT_SIZE_RANGE 0x0B12
#define GL_SMOOTH_LINE_WIDTH_RANGE 0x0B22
#define GL_PRIMITIVES_GENERATED 0x8C87
#define GL_PATCH_DEFAULT_OUTER_LEVEL 0x8E74
#define GL_PATCH_DEFAULT_INNER_LEVEL 0x8E73
#define GL_COMPUTE_SHADER 0x91B9
#define GL_STACK_OVERFLOW 0x0503
#define GL_STACK_UNDERFLOW 0x0504
#define GL_TEXTURE_SWIZZLE_RGBA 0x8E46
#define GL_QUADS 0x0007
#define GL_POLYGON 0x0009
#define GL_DEBUG_SOURCE_SHADER_COMPILER 0x8248
#define GLAPIENTRY

typedef void (*GLDEBUGPROC)(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                            const GLchar *message, const void *userParam);
typedef double GLdouble;

namespace abinitio_web {

// Why the last shader could not be made here (a stage WebGL2 does not have), or null.
inline const char *&UnsupportedStage() {
    static const char *why = nullptr;
    return why;
}

// glEnable / glDisable without the capabilities ES lacks (multisampling is the context's, smooth
// lines and program point size have no switch, seamless cube maps and restart are always on).
inline bool DesktopOnly(GLenum cap) {
    return cap == GL_MULTISAMPLE || cap == GL_LINE_SMOOTH || cap == GL_POLYGON_SMOOTH ||
           cap == GL_PROGRAM_POINT_SIZE || cap == GL_TEXTURE_CUBE_MAP_SEAMLESS ||
           cap == GL_PRIMITIVE_RESTART || cap == GL_DEBUG_OUTPUT || cap == GL_DEBUG_OUTPUT_SYNCHRONOUS ||
           cap == GL_POLYGON_OFFSET_LINE || (cap >= GL_CLIP_DISTANCE0 && cap < GL_CLIP_DISTANCE0 + 8);
}
inline void Enable(GLenum cap) {
    if (cap == GL_PRIMITIVE_RESTART) cap = GL_PRIMITIVE_RESTART_FIXED_INDEX;
    if (!DesktopOnly(cap)) glEnable(cap);
}
inline void Disable(GLenum cap) {
    if (!DesktopOnly(cap)) glDisable(cap);
}
inline GLboolean IsEnabled(GLenum cap) { return DesktopOnly(cap) ? GL_FALSE : glIsEnabled(cap); }

// The tessellation and geometry stages are not in WebGL2: no shader, and the reason kept.
inline GLuint CreateShader(GLenum type) {
    if (type == GL_TESS_CONTROL_SHADER || type == GL_TESS_EVALUATION_SHADER) {
        UnsupportedStage() = "tessellation shaders are not in WebGL2";
        return 0;
    }
    if (type == GL_GEOMETRY_SHADER) {
        UnsupportedStage() = "geometry shaders are not in WebGL2";
        return 0;
    }
    return glCreateShader(type);
}

// glMapBuffer: the whole buffer through glMapBufferRange (emscripten's FULL_ES3 keeps a copy and
// uploads it at glUnmapBuffer with glBufferSubData).
inline void *MapBuffer(GLenum target, GLenum access) {
    GLint size = 0;
    glGetBufferParameteriv(target, GL_BUFFER_SIZE, &size);
    GLbitfield bits = access == GL_READ_ONLY    ? GL_MAP_READ_BIT
                      : access == GL_WRITE_ONLY ? GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT
                                                : GL_MAP_READ_BIT | GL_MAP_WRITE_BIT;
    return size > 0 ? glMapBufferRange(target, 0, size, bits) : nullptr;
}

// glProgramUniform* (ES 3.1): the program made current for the call, then the previous one again.
template <typename F>
inline void WithProgram(GLuint program, F set) {
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    if (GLuint(previous) != program) glUseProgram(program);
    set();
    if (GLuint(previous) != program) glUseProgram(GLuint(previous));
}

// glTexParameteriv with GL_TEXTURE_SWIZZLE_RGBA (desktop only): the four swizzles one by one.
inline void TexParameteriv(GLenum target, GLenum name, const GLint *values) {
    if (name != GL_TEXTURE_SWIZZLE_RGBA) return glTexParameteriv(target, name, values);
    for (int i = 0; i < 4; i++) glTexParameteri(target, GL_TEXTURE_SWIZZLE_R + GLenum(i), values[i]);
}

// glMultiDrawArrays: one glDrawArrays each.
inline void MultiDrawArrays(GLenum mode, const GLint *first, const GLsizei *count, GLsizei n) {
    for (GLsizei i = 0; i < n; i++) glDrawArrays(mode, first[i], count[i]);
}

}  // namespace abinitio_web

#define glTexParameteriv abinitio_web::TexParameteriv
#define glMultiDrawArrays abinitio_web::MultiDrawArrays
// The compatibility profile's immediate mode, for the one demo that uses it: it compiles, but the
// browser build never starts that demo (it says why instead), so these are never called.
#define glBegin(mode) ((void)(mode))
#define glEnd() ((void)0)
#define glVertex2d(x, y) ((void)(x), (void)(y))
#define glVertex2f(x, y) ((void)(x), (void)(y))
#define glVertex3d(x, y, z) ((void)(x), (void)(y), (void)(z))
#define glVertex3f(x, y, z) ((void)(x), (void)(y), (void)(z))
#define glColor3d(r, g, b) ((void)(r), (void)(g), (void)(b))
#define glColor3f(r, g, b) ((void)(r), (void)(g), (void)(b))

#define glEnable abinitio_web::Enable
#define glDisable abinitio_web::Disable
#define glIsEnabled abinitio_web::IsEnabled
#define glCreateShader abinitio_web::CreateShader
#define glMapBuffer abinitio_web::MapBuffer
#define glClearDepth(d) glClearDepthf(GLfloat(d))
#define glDepthRange(n, f) glDepthRangef(GLfloat(n), GLfloat(f))
// No polygon modes, point sizes from the API, patches or debug output in WebGL2: these do nothing.
#define glPolygonMode(face, mode) ((void)(face), (void)(mode))
#define glPointSize(size) ((void)(size))
// not in WebGL2: the value asked for is left as the caller set it
#define GL_TEXTURE_WIDTH 0x1000
#define glGetTexLevelParameteriv(target, level, name, value) ((void)(target), (void)(level), (void)(name), (void)(value))
#define glPatchParameteri(name, value) ((void)(name), (void)(value))
#define glPatchParameterfv(name, values) ((void)(name), (void)(values))
#define glDebugMessageCallback(callback, user) ((void)(callback), (void)(user))
#define glDebugMessageControl(...) ((void)0)
#define glProgramUniform1i(p, l, a) abinitio_web::WithProgram(p, [&] { glUniform1i(l, a); })
#define glProgramUniform1ui(p, l, a) abinitio_web::WithProgram(p, [&] { glUniform1ui(l, a); })
#define glProgramUniform1f(p, l, a) abinitio_web::WithProgram(p, [&] { glUniform1f(l, a); })
#define glProgramUniform2i(p, l, a, b) abinitio_web::WithProgram(p, [&] { glUniform2i(l, a, b); })
#define glProgramUniform2f(p, l, a, b) abinitio_web::WithProgram(p, [&] { glUniform2f(l, a, b); })
#define glProgramUniform3f(p, l, a, b, c) abinitio_web::WithProgram(p, [&] { glUniform3f(l, a, b, c); })
#define glProgramUniform4f(p, l, a, b, c, d) abinitio_web::WithProgram(p, [&] { glUniform4f(l, a, b, c, d); })
#define glProgramUniform1iv(p, l, n, v) abinitio_web::WithProgram(p, [&] { glUniform1iv(l, n, v); })
#define glProgramUniform1fv(p, l, n, v) abinitio_web::WithProgram(p, [&] { glUniform1fv(l, n, v); })
#define glProgramUniform2fv(p, l, n, v) abinitio_web::WithProgram(p, [&] { glUniform2fv(l, n, v); })
#define glProgramUniform3fv(p, l, n, v) abinitio_web::WithProgram(p, [&] { glUniform3fv(l, n, v); })
#define glProgramUniform4fv(p, l, n, v) abinitio_web::WithProgram(p, [&] { glUniform4fv(l, n, v); })
#define glProgramUniformMatrix2fv(p, l, n, t, v) \
    abinitio_web::WithProgram(p, [&] { glUniformMatrix2fv(l, n, t, v); })
#define glProgramUniformMatrix3fv(p, l, n, t, v) \
    abinitio_web::WithProgram(p, [&] { glUniformMatrix3fv(l, n, t, v); })
#define glProgramUniformMatrix4fv(p, l, n, t, v) \
    abinitio_web::WithProgram(p, [&] { glUniformMatrix4fv(l, n, t, v); })

// What libepoxy answers: ES 3.0, no desktop extensions.
inline int epoxy_gl_version() { return 30; }
inline bool epoxy_is_desktop_gl() { return false; }
inline bool epoxy_has_gl_extension(const char *) { return false; }

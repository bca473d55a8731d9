#include "abinitio/GLXtras.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "abinitio/ContextResources.h"
#include "abinitio/FileCheck.h"
#include "abinitio/ShaderES.h"

namespace abinitio {

namespace {

std::string lastError;
void PrintToStderr(const std::string &message) { std::fprintf(stderr, "%s\n", message.c_str()); }
void (*errorHandler)(const std::string &) = PrintToStderr;
int errorCount = 0;

// Cached locations per program, and the names already reported missing.
struct ProgramCache {
    std::unordered_map<std::string, GLint> uniforms, attributes;
    std::set<std::string> reported;
};
// Per context (program names are per context), by program.
struct LocationCaches {
    std::map<GLuint, ProgramCache> programs;
};
std::map<GLuint, ProgramCache> &Caches() { return CurrentResources().Get<LocationCaches>().programs; }

void Report(const std::string &message) {
    lastError = message;
    errorHandler(message);
}

const char *StageName(GLint type) {
    switch (type) {
        case GL_VERTEX_SHADER:
            return "vertex shader";
        case GL_TESS_CONTROL_SHADER:
            return "tessellation control shader";
        case GL_TESS_EVALUATION_SHADER:
            return "tessellation evaluation shader";
        case GL_GEOMETRY_SHADER:
            return "geometry shader";
        case GL_FRAGMENT_SHADER:
            return "pixel (fragment) shader";
        case GL_COMPUTE_SHADER:
            return "compute shader";
    }
    return "shader";
}

// The line number a driver's log line refers to: Mesa writes "0:12(5): error", NVIDIA "0(12) : error".
int LogLineNumber(const std::string &logLine) {
    int file = 0, line = 0, column = 0;
    if (std::sscanf(logLine.c_str(), "%d:%d(%d)", &file, &line, &column) == 3) return line;
    if (std::sscanf(logLine.c_str(), "%d(%d)", &file, &line) == 2) return line;
    return 0;
}

// The compile log, each message followed by the source line it names.
std::string AnnotateLog(const std::string &log, const std::string &source) {
    std::vector<std::string> sourceLines;
    std::istringstream src(source);
    for (std::string l; std::getline(src, l);) sourceLines.push_back(l);
    std::ostringstream out;
    std::istringstream in(log);
    for (std::string l; std::getline(in, l);) {
        if (l.empty()) continue;
        out << "  " << l << "\n";
        int n = LogLineNumber(l);
        if (n >= 1 && n <= int(sourceLines.size())) {
            std::string s = sourceLines[n - 1];
            s.erase(0, s.find_first_not_of(" \t"));
            out << "    line " << n << ": " << s << "\n";
        }
    }
    return out.str();
}

// The uniforms' initial values that each ES shader had to give up, by shader, set once it is linked.
std::map<GLuint, std::vector<UniformDefault>> &ESDefaults() {
    static std::map<GLuint, std::vector<UniformDefault>> defaults;
    return defaults;
}

// Sets in program the initial values its ES shaders' uniforms were declared with.
void SetESDefaults(GLuint program, std::initializer_list<GLuint> shaders) {
    GLint previous = 0;
    bool any = false;
    for (GLuint s : shaders) {
        auto found = ESDefaults().find(s);
        if (!s || found == ESDefaults().end()) continue;
        if (!any) glGetIntegerv(GL_CURRENT_PROGRAM, &previous), glUseProgram(program), any = true;
        for (const UniformDefault &d : found->second) {
            GLint l = glGetUniformLocation(program, d.name.c_str());
            if (l < 0) continue;
            const std::vector<float> &v = d.values;
            GLsizei n = GLsizei(v.size());
            switch (UniformKindOf(d.type)) {
                case UniformKind::Matrix:
                    if (n == 4) glUniformMatrix2fv(l, 1, GL_FALSE, v.data());
                    if (n == 9) glUniformMatrix3fv(l, 1, GL_FALSE, v.data());
                    if (n == 16) glUniformMatrix4fv(l, 1, GL_FALSE, v.data());
                    break;
                case UniformKind::Float:
                    if (n == 1) glUniform1fv(l, 1, v.data());
                    if (n == 2) glUniform2fv(l, 1, v.data());
                    if (n == 3) glUniform3fv(l, 1, v.data());
                    if (n == 4) glUniform4fv(l, 1, v.data());
                    break;
                case UniformKind::Int: {  // int, bool, ivecN, bvecN
                    std::vector<GLint> iv(v.begin(), v.end());
                    if (n == 1) glUniform1iv(l, 1, iv.data());
                    if (n == 2) glUniform2iv(l, 1, iv.data());
                    if (n == 3) glUniform3iv(l, 1, iv.data());
                    if (n == 4) glUniform4iv(l, 1, iv.data());
                    break;
                }
                case UniformKind::Uint: {  // uint, uvecN (the iv forms are INVALID_OPERATION for them)
                    std::vector<GLuint> uv(v.begin(), v.end());
                    if (n == 1) glUniform1uiv(l, 1, uv.data());
                    if (n == 2) glUniform2uiv(l, 1, uv.data());
                    if (n == 3) glUniform3uiv(l, 1, uv.data());
                    if (n == 4) glUniform4uiv(l, 1, uv.data());
                    break;
                }
                case UniformKind::None:
                    break;
            }
        }
    }
    if (any) glUseProgram(GLuint(previous));
}

GLuint Compile(const char *code, GLint type, const std::string &origin) {
    if (!code) {
        Report(std::string("no code given for the ") + StageName(type));
        return 0;
    }
    bool es = ContextIsES();
    GLuint shader = glCreateShader(type);
    if (!shader) {
        Report(std::string("cannot make a ") + StageName(type) + origin +
               (es ? " (OpenGL ES 3.0 / WebGL2 has no such stage)" : ""));
        return 0;
    }
    ESShader rewritten;
    if (es) {  // the desktop text as ES 3.0 (#version 300 es), written once for both
        rewritten = ShaderToES(code, type == GL_VERTEX_SHADER     ? ShaderStage::Vertex
                                     : type == GL_FRAGMENT_SHADER ? ShaderStage::Fragment
                                                                  : ShaderStage::Other);
        if (!rewritten.error.empty()) Report(std::string(StageName(type)) + origin + ": " + rewritten.error);
        code = rewritten.code.c_str();
        ESDefaults()[shader] = rewritten.defaults;
    } else {
        ESDefaults().erase(shader);
    }
    glShaderSource(shader, 1, &code, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok) return shader;
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    DeleteShader(shader);
    Report(std::string("cannot compile ") + StageName(type) + origin + ":\n" +
           AnnotateLog(log.c_str(), code));
    return 0;
}

}  // namespace

bool ContextIsES() {
    const GLubyte *version = glGetString(GL_VERSION);
    return version && std::strncmp(reinterpret_cast<const char *>(version), "OpenGL ES", 9) == 0;
}

void SetShaderErrorHandler(void (*handler)(const std::string &)) {
    errorHandler = handler ? handler : PrintToStderr;
}
const std::string &LastShaderError() { return lastError; }

GLuint CompileShaderViaCode(const char **code, GLint type) {
    return Compile(code ? *code : nullptr, type, "");
}
GLuint CompileShaderViaCode(const char *code, GLint type) { return Compile(code, type, ""); }

GLuint CompileShaderViaFile(const char *filename, GLint type) {
    // ReadTextFile refuses a folder or FIFO (which would block here) and says why.
    std::string text, why;
    if (!ReadTextFile(filename ? filename : "", text, &why)) {
        Report(std::string("cannot read ") + StageName(type) + " file " + why);
        return 0;
    }
    return Compile(text.c_str(), type, std::string(" in ") + filename);
}

GLuint LinkProgram(GLuint vs, GLuint tcs, GLuint tes, GLuint gs, GLuint ps) {
    if (!vs || !ps) return 0;
    GLuint program = glCreateProgram();
    Caches().erase(program);  // a new program may reuse a deleted one's id
    for (GLuint s : {vs, tcs, tes, gs, ps})
        if (s) glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : {vs, tcs, tes, gs, ps})
        if (s) glDetachShader(program, s);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok) SetESDefaults(program, {vs, tcs, tes, gs, ps});
    if (ok) return program;
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    Report("cannot link shader program:\n  " + std::string(log.c_str()));
    return 0;
}

GLuint LinkProgram(GLuint vs, GLuint ps) { return LinkProgram(vs, 0, 0, 0, ps); }

GLuint LinkProgramViaCode(const char **vCode, const char **tcsCode, const char **tesCode, const char **gCode,
                          const char **pCode) {
    struct Stage {
        const char **code;
        GLint type;
        GLuint id;
    } stages[] = {{vCode, GL_VERTEX_SHADER, 0},
                  {tcsCode, GL_TESS_CONTROL_SHADER, 0},
                  {tesCode, GL_TESS_EVALUATION_SHADER, 0},
                  {gCode, GL_GEOMETRY_SHADER, 0},
                  {pCode, GL_FRAGMENT_SHADER, 0}};
    bool ok = true;
    for (Stage &s : stages) {
        bool optional = s.type != GL_VERTEX_SHADER && s.type != GL_FRAGMENT_SHADER;
        if (optional && (!s.code || !*s.code)) continue;
        s.id = CompileShaderViaCode(s.code, s.type);
        ok = ok && s.id;
    }
    GLuint program =
        ok ? LinkProgram(stages[0].id, stages[1].id, stages[2].id, stages[3].id, stages[4].id) : 0;
    for (Stage &s : stages)
        if (s.id) DeleteShader(s.id);
    return program;
}

GLuint LinkProgramViaCode(const char **vertexCode, const char **pixelCode) {
    return LinkProgramViaCode(vertexCode, nullptr, nullptr, nullptr, pixelCode);
}

GLuint LinkProgramViaFile(const char *vertexFile, const char *pixelFile) {
    GLuint vs = CompileShaderViaFile(vertexFile, GL_VERTEX_SHADER);
    GLuint ps = CompileShaderViaFile(pixelFile, GL_FRAGMENT_SHADER);
    GLuint program = vs && ps ? LinkProgram(vs, ps) : 0;
    if (vs) DeleteShader(vs);
    if (ps) DeleteShader(ps);
    return program;
}

void DeleteShader(GLuint shader) {
    ESDefaults().erase(shader);
    if (shader) glDeleteShader(shader);
}

void DeleteProgram(GLuint program) {
    Caches().erase(program);
    if (program) glDeleteProgram(program);
}

// Looks a name up once per program; reports a missing one once.
static GLint CachedLocation(GLuint program, const char *name, bool uniform) {
    if (!program || !name) return -1;
    ProgramCache &cache = Caches()[program];
    auto &table = uniform ? cache.uniforms : cache.attributes;
    auto it = table.find(name);
    if (it != table.end()) return it->second;
    GLint location = uniform ? glGetUniformLocation(program, name) : glGetAttribLocation(program, name);
    table[name] = location;
    if (location < 0 && cache.reported.insert(name).second)
        std::fprintf(stderr, "note: program %u has no active %s named '%s' (misspelt, or optimised away?)\n",
                     program, uniform ? "uniform" : "attribute", name);
    return location;
}

GLint UniformLocation(GLuint program, const char *name) { return CachedLocation(program, name, true); }
GLint AttributeLocation(GLuint program, const char *name) { return CachedLocation(program, name, false); }

// Runs set(location) when the uniform exists.
template <typename F>
static bool WithUniform(GLuint program, const char *name, F set) {
    GLint location = UniformLocation(program, name);
    if (location < 0) return false;
    set(location);
    return true;
}

bool SetUniform(GLuint p, const char *n, int i) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform1i(p, l, i); });
}
bool SetUniform(GLuint p, const char *n, GLuint i) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform1ui(p, l, i); });
}
bool SetUniform(GLuint p, const char *n, bool b) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform1i(p, l, b ? 1 : 0); });
}
bool SetUniform(GLuint p, const char *n, float f) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform1f(p, l, f); });
}
bool SetUniform(GLuint p, const char *n, double f) { return SetUniform(p, n, float(f)); }
bool SetUniform(GLuint p, const char *n, vec2 v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform2f(p, l, v.x, v.y); });
}
bool SetUniform(GLuint p, const char *n, vec3 v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform3f(p, l, v.x, v.y, v.z); });
}
bool SetUniform(GLuint p, const char *n, vec4 v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform4f(p, l, v.x, v.y, v.z, v.w); });
}
bool SetUniform(GLuint p, const char *n, int2 v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform2i(p, l, v.i1, v.i2); });
}
bool SetUniform(GLuint p, const char *n, const mat3 &m) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniformMatrix3fv(p, l, 1, GL_TRUE, &m[0][0]); });
}
bool SetUniform(GLuint p, const char *n, const mat4 &m) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniformMatrix4fv(p, l, 1, GL_TRUE, &m[0][0]); });
}
bool SetUniform(GLuint p, const char *n, int count, const mat4 *m) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniformMatrix4fv(p, l, count, GL_TRUE, &m[0][0][0]); });
}
bool SetUniform1v(GLuint p, const char *n, int count, const float *v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform1fv(p, l, count, v); });
}
bool SetUniform1v(GLuint p, const char *n, int count, const int *v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform1iv(p, l, count, v); });
}
bool SetUniformv(GLuint p, const char *n, int count, const float *v) { return SetUniform1v(p, n, count, v); }
bool SetUniform2v(GLuint p, const char *n, int count, const float *v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform2fv(p, l, count, v); });
}
bool SetUniform3v(GLuint p, const char *n, int count, const float *v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform3fv(p, l, count, v); });
}
bool SetUniform4v(GLuint p, const char *n, int count, const float *v) {
    return WithUniform(p, n, [&](GLint l) { glProgramUniform4fv(p, l, count, v); });
}
bool SetUniform3v(GLuint p, const char *n, int count, const float *points, const mat4 &m) {
    std::vector<vec3> xformed(size_t(count > 0 ? count : 0));
    for (int i = 0; i < count; i++) {
        vec4 q = m * vec4(points[3 * i], points[3 * i + 1], points[3 * i + 2], 1);
        xformed[size_t(i)] = vec3(q.x, q.y, q.z);
    }
    return SetUniform3v(p, n, count, count > 0 ? &xformed[0].x : nullptr);
}

GLint VertexAttribPointer(GLuint program, const char *name, GLint ncomponents, GLsizei stride,
                          const void *offset) {
    GLint location = AttributeLocation(program, name);
    if (location < 0) return -1;
    glEnableVertexAttribArray(GLuint(location));
    glVertexAttribPointer(GLuint(location), ncomponents, GL_FLOAT, GL_FALSE, stride, offset);
    return location;
}

GLint VertexAttribPointer(GLuint program, const char *name, GLint ncomponents, GLsizei stride,
                          size_t offset) {
    return VertexAttribPointer(program, name, ncomponents, stride, reinterpret_cast<const void *>(offset));
}

static const char *ErrorName(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
    }
    return "unknown GL error";
}

int PrintGLErrors(const char *title) {
    int n = 0;
    for (GLenum e; (e = glGetError()) != GL_NO_ERROR && n < 100; n++)
        std::fprintf(stderr, "%s%s%s (0x%x)\n", title ? title : "", title ? ": " : "GL error: ", ErrorName(e),
                     e);
    errorCount += n;
    return n;
}

// The last GL error the debug callback printed, so that a run of identical ones prints once.
static std::string lastDebugError;

static void GLAPIENTRY DebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                    const GLchar *message, const void *user) {
    // Compile errors are reported by CompileShaderViaCode, with the source line; do not repeat them.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
    if (type == GL_DEBUG_TYPE_ERROR) {
        errorCount++;
        // Once the GL is out of memory every later call fails alike: the first says what could not be
        // allocated, and the identical ones after it are counted (GLErrorCount) but not printed.
        std::string text = message ? message : "";
        if (text == lastDebugError) return;
        lastDebugError = text;
        std::fprintf(stderr, "GL error: %s\n", text.c_str());
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        std::fprintf(stderr, "GL warning: %s\n", message);
    }
}

void EnableDebugOutput() {
    if (epoxy_gl_version() < 43 && !epoxy_has_gl_extension("GL_KHR_debug")) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // report inside the offending call, so a debugger stops there
    glDebugMessageCallback(DebugMessage, nullptr);
}

int GLErrorCount() { return errorCount; }
void ResetGLErrorCount() {
    errorCount = 0;
    lastDebugError.clear();
}

std::string GLInfoText() {
    auto str = [](GLenum e) {
        const GLubyte *s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char *>(s)) : std::string("?");
    };
    auto integer = [](GLenum e) {
        GLint v = 0;
        glGetIntegerv(e, &v);
        glGetError();  // a limit this context lacks reads as 0 rather than an error
        return v;
    };
    GLint mask = integer(GL_CONTEXT_PROFILE_MASK);
    std::string profile = mask & GL_CONTEXT_CORE_PROFILE_BIT            ? "core"
                          : mask & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT ? "compatibility"
                                                                        : "unknown";
    std::ostringstream out;
    out << "vendor:                  " << str(GL_VENDOR) << "\n"
        << "renderer:                " << str(GL_RENDERER) << "\n"
        << "GL version:              " << str(GL_VERSION) << "\n"
        << "GLSL version:            " << str(GL_SHADING_LANGUAGE_VERSION) << "\n"
        << "profile:                 " << profile << "\n"
        << "max texture size:        " << integer(GL_MAX_TEXTURE_SIZE) << "\n"
        << "max samples:             " << integer(GL_MAX_SAMPLES) << "\n"
        << "max texture units:       " << integer(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS) << "\n"
        << "max vertex attributes:   " << integer(GL_MAX_VERTEX_ATTRIBS) << "\n"
        << "max tessellation level:  " << integer(GL_MAX_TESS_GEN_LEVEL) << "\n"
        << "max patch vertices:      " << integer(GL_MAX_PATCH_VERTICES) << "\n"
        << "max geometry vertices:   " << integer(GL_MAX_GEOMETRY_OUTPUT_VERTICES) << "\n"
        << "max uniform components:  " << integer(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS) << "\n";
    return out.str();
}

}  // namespace abinitio

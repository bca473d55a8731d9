#include "abinitio/ShaderFile.h"

#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace abinitio {

namespace {

bool Exists(const std::string &path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

// The source line GLXtras quotes first ("    line 42: ..."), or 0 if the message quotes none.
int FirstQuotedLine(const std::string &message) {
    const std::string tag = "\n    line ";
    size_t at = message.find(tag);
    return at == std::string::npos ? 0 : std::atoi(message.c_str() + at + tag.size());
}

// A one-line account of the last shader error, for a title bar.
std::string Summary(const std::string &name, const std::string &message, const std::string &outcome) {
    std::string what = "compile error";
    if (message.rfind("cannot read", 0) == 0)
        what = "cannot read the file";
    else if (message.rfind("cannot link", 0) == 0)
        what = "link error";
    else if (int line = FirstQuotedLine(message))
        what += " at line " + std::to_string(line);
    return name + ": " + what + " (" + outcome + ")";
}

}  // namespace

std::string FindShaderFile(const std::string &name, const std::string &sourceDir) {
    if (const char *dir = std::getenv("ABINITIO_SHADER_DIR"); dir && *dir) {
        std::string path = std::string(dir) + "/" + name;
        if (Exists(path)) return path;
    }
    if (!sourceDir.empty()) {
        std::string path = sourceDir + "/demos/shaders/" + name;
        if (Exists(path)) return path;
    }
    return "";
}

GLuint ReloadableProgram::BuildFromFile() {
    GLuint vs = CompileShaderViaCode(vertex.c_str(), GL_VERTEX_SHADER);
    if (!vs) {
        status = name + ": the vertex shader does not compile";
        return 0;
    }
    GLuint ps = CompileShaderViaFile(path.c_str(), GL_FRAGMENT_SHADER);
    GLuint program = ps ? LinkProgram(vs, ps) : 0;
    DeleteShader(vs);
    if (ps) DeleteShader(ps);
    if (!program) status = Summary(name, LastShaderError(), "kept the last good shader");
    return program;
}

bool ReloadableProgram::Create(const char *vertexCode, const std::string &filePath, const char *fallbackCode,
                               double now) {
    vertex = vertexCode ? vertexCode : "";
    path = filePath;
    name = path.empty() ? "pixel shader" : std::filesystem::path(path).filename().string();
    status.clear();
    lastCheck = now;
    if (!path.empty()) {
        // Note the time first, so a save during the build is still seen by the next Update.
        std::error_code ec;
        stamp = std::filesystem::last_write_time(path, ec);
        haveStamp = !ec;
        if (GLuint p = BuildFromFile()) {
            current.Reset(p);
            return true;
        }
    }
    if (!fallbackCode) return false;
    const char *v = vertex.c_str();
    GLuint p = LinkProgramViaCode(&v, &fallbackCode);
    if (!p) return false;
    current.Reset(p);
    if (!status.empty())  // the file failed: say so, but run on the built-in copy
        status = Summary(name, LastShaderError(), "using the built-in copy");
    return true;
}

bool ReloadableProgram::Update(double now) {
    if (path.empty()) return false;
    if (now >= lastCheck && now - lastCheck < interval) return false;
    lastCheck = now;
    std::error_code ec;
    auto time = std::filesystem::last_write_time(path, ec);
    if (ec) return false;  // mid-save (some editors replace the file): look again later
    if (haveStamp && time == stamp) return false;
    stamp = time;
    haveStamp = true;
    GLuint p = BuildFromFile();
    if (!p) {
        std::fprintf(stderr, "%s\n", status.c_str());
        return false;
    }
    current.Reset(p);
    status.clear();
    std::fprintf(stderr, "%s: reloaded\n", name.c_str());
    return true;
}

}  // namespace abinitio

// ShaderFile.h: a pixel shader kept in its own .glsl file (sec. 3.2: "RayTrace.glsl can be changed
// without the need to recompile the application"), rebuilt while the program runs whenever the file
// is saved. A copy compiled into the binary is the fallback when no file is found.
#pragma once
#include <filesystem>
#include <string>

#include "abinitio/GLObjects.h"

namespace abinitio {

// The editable copy of a shader called name: $ABINITIO_SHADER_DIR/name if that variable is set and
// the file exists, else sourceDir/demos/shaders/name if it exists, else "" (run from an installed
// binary: only the embedded copy is available).
std::string FindShaderFile(const std::string &name, const std::string &sourceDir);

// A program of an inline vertex shader and a pixel shader read from a file that is watched for
// changes. A failed rebuild keeps the last good program and leaves a one-line Status().
class ReloadableProgram {
public:
    // Builds from the file at path (when path is not empty), else, or if the file does not build,
    // from fallbackCode (may be null). False if nothing builds. now is the caller's clock.
    bool Create(const char *vertexCode, const std::string &path, const char *fallbackCode, double now = 0);
    // Looks at the file's modification time when interval seconds (of now) have passed since the last
    // look (or the clock went back); rebuilds if it changed. True when a new program was installed.
    bool Update(double now);
    // The program to use (0 before a successful Create).
    GLuint program() const { return current; }
    // "" after a good build, else e.g. "raytrace.glsl: compile error at line 42 (kept the last good shader)".
    const std::string &Status() const { return status; }
    // The watched file ("" when built from the fallback only).
    const std::string &Path() const { return path; }
    // How often (seconds of the caller's clock) the file is looked at.
    double interval = 0.5;

private:
    // Compiles the file with the vertex code; 0 (and a message in status) on failure.
    GLuint BuildFromFile();
    std::string vertex, path, name, status;
    Program current;
    std::filesystem::file_time_type stamp{};
    bool haveStamp = false;
    double lastCheck = 0;
};

}  // namespace abinitio

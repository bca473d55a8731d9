// ShaderES.h: the desktop shaders (#version 410 core) rewritten for OpenGL ES 3.0 / WebGL2
// (#version 300 es), so that every shader is written once. No GL here: the GL library applies it
// when the context is ES, and sets the uniforms' initial values the rewrite had to take out.
#pragma once
#include <string>
#include <vector>

namespace abinitio {

enum class ShaderStage { Vertex, Fragment, Other };

// A uniform's initial value, taken out of the declaration (ES has no uniform initializers).
struct UniformDefault {
    std::string type, name;     // e.g. "vec3", "lightVec"
    std::vector<float> values;  // as many as the type has components (bool and int as 0 / 1 / n)
};

struct ESShader {
    std::string code;                      // the ES 3.0 text
    std::vector<UniformDefault> defaults;  // to set after linking
    std::string error;                     // why a desktop construct could not be rewritten ("" if none)
};

// The ES 3.0 text of a desktop GLSL shader: "#version 300 es" on the first line, default
// precisions, no layout(location) on the varyings, no noperspective, and the uniform initializers
// moved into defaults. Text without a #version line gets one.
ESShader ShaderToES(const std::string &code, ShaderStage stage);

// How many floats a GLSL type has (float 1, vec3 3, mat4 16, bool 1, ...), or 0 for another type.
int ComponentCount(const std::string &type);

// Which glUniform family sets a uniform of a GLSL type: Float glUniformNfv (float, vecN), Int
// glUniformNiv (int, ivecN, bool, bvecN), Uint glUniformNuiv (uint, uvecN: ES refuses the iv forms
// for them), Matrix glUniformMatrixNfv (matN); None for another type.
enum class UniformKind { None, Float, Int, Uint, Matrix };
UniformKind UniformKindOf(const std::string &type);

}  // namespace abinitio

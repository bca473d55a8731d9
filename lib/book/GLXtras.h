// GLXtras.h: the book's GLSL conveniences (sec. 2.3): compile and link shaders, set uniforms and
// vertex attributes by name, report GL errors; without the abinitio:: prefix. Brings in VecMat.h.
#pragma once
#include "VecMat.h"
#include "abinitio/GLXtras.h"

using abinitio::AttributeLocation;
using abinitio::CompileShaderViaCode;
using abinitio::CompileShaderViaFile;
using abinitio::DeleteProgram;
using abinitio::LinkProgram;
using abinitio::LinkProgramViaCode;
using abinitio::LinkProgramViaFile;
using abinitio::PrintGLErrors;
using abinitio::SetUniform;
using abinitio::SetUniform1v;
using abinitio::SetUniform2v;
using abinitio::SetUniform3v;
using abinitio::SetUniform4v;
using abinitio::SetUniformv;
using abinitio::UniformLocation;
using abinitio::VertexAttribPointer;

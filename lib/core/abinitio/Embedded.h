// Embedded.h: text files (shaders, data) compiled into the binary, looked up by file name.
#pragma once
#include <string>

namespace abinitio {

// The embedded text of a file from demos/shaders or demos/data, or nullptr if none has that name.
const char *EmbeddedText(const std::string &name);

// Registers one embedded file at static-initialisation time (used by the generated sources).
struct EmbeddedRegistrar {
    EmbeddedRegistrar(const char *name, const char *text);
};

}  // namespace abinitio

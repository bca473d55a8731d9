#include "abinitio/Embedded.h"

#include <map>

namespace abinitio {

// A function-local map, so registration works whatever the static-initialisation order.
static std::map<std::string, const char *> &Table() {
    static std::map<std::string, const char *> table;
    return table;
}

EmbeddedRegistrar::EmbeddedRegistrar(const char *name, const char *text) { Table()[name] = text; }

const char *EmbeddedText(const std::string &name) {
    auto it = Table().find(name);
    return it == Table().end() ? nullptr : it->second;
}

}  // namespace abinitio

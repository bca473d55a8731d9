// ToolBench.h: 'abinitio bench', frame timing of the demos rendered headless.
#pragma once
#include <string>
#include <vector>

namespace abinitio::tool {

// Times each demo and variant (all when args name none) and prints one line each; returns an exit code.
int Bench(const std::vector<std::string> &args);

}  // namespace abinitio::tool

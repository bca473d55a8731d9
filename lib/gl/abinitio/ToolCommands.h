// ToolCommands.h: the commands of abinitio::Main (the tool and students' programs); each takes the arguments
// after its name and returns an exit code.
#pragma once
#include <string>
#include <vector>

namespace abinitio::tool {

using Args = std::vector<std::string>;

int List(const Args &args);
int Run(const Args &args);
int Render(const Args &args);
int Gallery(const Args &args);
int Info(const Args &args);
int View(const Args &args);

// Parses "WxH" into positive width and height; false if malformed.
bool ParseSize(const std::string &text, int &width, int &height);

}  // namespace abinitio::tool

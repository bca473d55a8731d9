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

// The largest side --size accepts: 8192 x 8192 with 4x multisampling already takes about 1.5 GB, and
// larger sizes fail late ("framebuffer incomplete") or exhaust memory, so they are refused up front.
constexpr int kMaxSizeSide = 8192;

// Parses "WxH" into width and height of 1 to kMaxSizeSide; false if malformed or too large.
bool ParseSize(const std::string &text, int &width, int &height);

// Parses a --samples count: a whole decimal number of 0 to 64 (no GL allows more); false for "abc",
// "4x" or "-1".
bool ParseSamples(const std::string &text, int &samples);

// The message for a --size value that ParseSize refused: what is wrong with text, in words.
std::string SizeError(const std::string &text);

}  // namespace abinitio::tool

// FileCheck.h: checks shared by the file readers, so that a bad path fails with a clear message
// instead of blocking (a FIFO in open()), reading without end (/dev/zero) or allocating without bound.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace abinitio {

// The limits of the readers, kept together (and out of the widely included Image.h and Events.h).
// The most bytes a text file (scene, patch file, shader) is read into memory for.
constexpr uintmax_t kMaxTextFileBytes = 64u << 20;
// An events script, read whole and played one event a frame: its most events and file bytes.
constexpr size_t kMaxEvents = 100000;
constexpr uintmax_t kMaxEventsFileBytes = 16u << 20;
// The largest image ReadImage decodes: a side of at most kMaxImageSide pixels and at most
// kMaxImagePixels in all (256 MB as RGBA), checked from the header before any pixel is decoded.
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 64ll << 20;
// The most bytes of an image file ReadImage reads.
constexpr uintmax_t kMaxImageFileBytes = 256u << 20;

// True if path names a regular file of at most maxBytes (0: any size), which *size receives; false
// with "PATH: why" in *error for a missing file, a folder, a FIFO, device or socket, or a larger file.
// Uses stat, which never blocks, so it is safe before any open().
bool CheckRegularFile(const std::string &path, std::string *error, uintmax_t maxBytes = 0,
                      uintmax_t *size = nullptr);

// Reads the whole of a regular file of at most maxBytes into text; false with "PATH: why" in *error.
// Opens without blocking and checks the opened file again, so a file swapped for a FIFO cannot hang it.
bool ReadTextFile(const std::string &path, std::string &text, std::string *error,
                  uintmax_t maxBytes = kMaxTextFileBytes);

// Why a file of this st_mode cannot be read as data ("is a FIFO (named pipe), not a regular file"),
// or null for a regular file.
const char *NotRegularReason(unsigned mode);

// A size in words for messages: "512 bytes", "3.2 MB".
std::string SizeInWords(uintmax_t bytes);

}  // namespace abinitio

// libFuzzer harness: the scene-file parser; whatever it accepts must survive Format and Parse again.
#include "FuzzInput.h"
#include "abinitio/SceneFile.h"

using namespace abinitio;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    std::string text(reinterpret_cast<const char *>(data), size), error;
    std::vector<SceneEntry> entries, again;
    if (!SceneFile::Parse(text, "fuzz.scene", &entries, &error)) {
        fuzz::Check(!error.empty(), "failed without a message");
        return 0;
    }
    std::string written = SceneFile::Format(entries);
    fuzz::Check(SceneFile::Parse(written, "again.scene", &again, &error), "its own output does not parse");
    fuzz::Check(again.size() == entries.size(), "round trip changed the entry count");
    for (size_t i = 0; i < entries.size(); i++)
        fuzz::Check(again[i].mesh == entries[i].mesh && again[i].texture == entries[i].texture,
                    "round trip changed a path");
    return 0;
}

// libFuzzer harness: the Bezier patch file (.bpt) reader; a failure leaves the patches unchanged.
#include "FuzzInput.h"
#include "abinitio/BezierPatch.h"

using namespace abinitio;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    std::string path = fuzz::InputFile(data, size, ".bpt"), error;
    std::vector<BezierPatch> patches;
    if (!ReadBezierPatches(path, patches, &error)) {
        fuzz::Check(!error.empty(), "failed without a message");
        fuzz::Check(patches.empty(), "a failed read left patches behind");
    }
    return 0;
}

// libFuzzer harness: ReadImage (libjpeg-turbo for JPEG, libpng for PNG, stb for the rest).
#include "FuzzInput.h"
#include "abinitio/Image.h"

using namespace abinitio;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    std::string path = fuzz::InputFile(data, size, ".img"), error;
    Image image;
    if (ReadImage(path, image, &error))
        fuzz::Check(image.pixels.size() == size_t(image.width) * image.height * 4 && !image.Empty(),
                    "pixels do not match the size");
    else
        fuzz::Check(!error.empty(), "failed without a message");
    return 0;
}

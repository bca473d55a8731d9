// test.cpp: runs @PROJECT@ in a window (under Xvfb when there is no display), has it save its first
// frame, and checks pixels: the corner is the white background, the middle of the triangle is a mix
// of red, green and blue. Exit code 0: passed, 1: failed, 77: skipped (no display and no xvfb-run).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "abinitio/Image.h"

int main() {
    std::string command = std::string("'") + PROGRAM + "' --screenshot '" + SCREENSHOT + "'";
    if (!std::getenv("DISPLAY")) {
        if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
            std::printf("skipped: no display and no xvfb-run (apt install xvfb)\n");
            return 77;
        }
        command = "xvfb-run -a -s '-screen 0 1024x768x24' " + command;
    }
    std::remove(SCREENSHOT);
    if (std::system(command.c_str()) != 0) {
        std::printf("FAIL: %s\n", command.c_str());
        return 1;
    }
    abinitio::Image image;
    std::string error;
    if (!abinitio::ReadImage(SCREENSHOT, image, &error)) {
        std::printf("FAIL: %s\n", error.c_str());
        return 1;
    }
    // The triangle's centroid, (.133, 0) in clip coordinates, and a corner, in framebuffer pixels.
    const uint8_t *middle = image.At(int(image.width * (1 + .4f / 3) / 2), image.height / 2);
    const uint8_t *corner = image.At(4, 4);
    bool white = corner[0] > 240 && corner[1] > 240 && corner[2] > 240;
    bool mixed = middle[0] > 40 && middle[1] > 40 && middle[2] > 40 && !(middle[0] > 240 && middle[1] > 240);
    std::printf("%s: corner (%d, %d, %d) is the white background\n", white ? "ok" : "FAIL", corner[0],
                corner[1], corner[2]);
    std::printf("%s: middle (%d, %d, %d) mixes red, green and blue\n", mixed ? "ok" : "FAIL", middle[0],
                middle[1], middle[2]);
    return white && mixed ? 0 : 1;
}

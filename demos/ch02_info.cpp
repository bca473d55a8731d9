// ch02_info.cpp — Exercise part 2: VersionGL (book section 2.4)
// Shows what the OpenGL driver offers: vendor, renderer, GL and GLSL versions, profile and the
// limits later chapters depend on (texture size, samples, tessellation level, geometry vertices).
// `abinitio info` prints the same text.
// Differs from the book: VersionGL prints to the console; here the same facts are drawn in the window.
// Keys and variants: see the registration below.
#include <algorithm>

#include "abinitio/DebugText.h"
#include "abinitio/Demo.h"

using namespace abinitio;

namespace {

class Info : public Demo {
public:
    bool Init() override {
        text = GLInfoText();
        return true;
    }
    void Display(double) override {
        glClearColor(0.1f, 0.15f, 0.3f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        // Two columns, label and value, since the glyphs are proportional; scaled to fit the window.
        float scale = std::max(0.5f, std::min(3.f, Width() / 400.f)), line = DebugText::LineHeight(scale);
        float x = 6 * scale, y = Height() - 6 * scale, valueX = x + 150 * scale;
        writer.Draw("OpenGL on this machine", x, y, Width(), Height(), scale, vec3(1, 1, 0.5f));
        y -= 2 * line;
        for (size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos;
             start = end + 1, y -= line) {
            std::string row = text.substr(start, end - start);
            size_t colon = row.find(':');
            writer.Draw(row.substr(0, colon + 1), x, y, Width(), Height(), scale, vec3(0.7f, 0.8f, 1));
            size_t value = row.find_first_not_of(' ', colon + 1);
            if (value != std::string::npos)
                writer.Draw(row.substr(value), valueX, y, Width(), Height(), scale);
        }
    }

private:
    std::string text;
    DebugText writer;
};

ABINITIO_DEMO(Info, {.id = "info",
                     .chapter = 2,
                     .section = "2.4",
                     .title = "VersionGL: the driver's versions and limits",
                     .machineDependent = true});

}  // namespace

#include "abinitio/ContactSheet.h"

#include <algorithm>
#include <cstring>

#include "abinitio/DebugText.h"
#include "abinitio/Headless.h"

namespace abinitio {

namespace {

// Copies picture into sheet with its lower left corner at (x, y).
void Paste(const Image &picture, Image &sheet, int x, int y) {
    for (int row = 0; row < picture.height; row++)
        std::memcpy(sheet.At(x, y + row), picture.At(0, row), size_t(picture.width) * 4);
}

// A strip of width x kSheetLabelHeight pixels with text in white on dark grey, drawn with DebugText
// (no font file) in the core-profile headless context, which must be current.
Image Label(DebugText &writer, const std::string &text, int width, std::string *error) {
    RenderTarget strip;
    if (!strip.Create(width, kSheetLabelHeight, 0, error)) return Image();
    glBindFramebuffer(GL_FRAMEBUFFER, strip.DrawFramebuffer());
    glViewport(0, 0, width, kSheetLabelHeight);
    glClearColor(.12f, .12f, .12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    writer.Draw(text, 4, kSheetLabelHeight - 3, width, kSheetLabelHeight, 1, vec3(1, 1, 1));
    return strip.Read();
}

}  // namespace

bool RenderContactSheet(const std::vector<const DemoInfo *> &demos, const SheetLayout &layout, Image &sheet,
                        std::vector<std::string> *failed, std::string *error) {
    int columns = std::max(1, std::min(layout.columns, int(demos.size())));
    int rows = (int(demos.size()) + columns - 1) / columns;
    int cellHeight = layout.cellHeight + kSheetLabelHeight;
    sheet = Image(columns * layout.cellWidth, rows * cellHeight);
    for (size_t p = 0; p < sheet.pixels.size(); p++)
        sheet.pixels[p] = p % 4 == 3 ? 255 : 60;  // grey: not rendered
    // The lower left corner of cell i's label strip (its picture sits on top of it).
    auto corner = [&](size_t i, int &x, int &y) {
        x = int(i % columns) * layout.cellWidth;
        y = sheet.height - (int(i / columns) + 1) * cellHeight;
    };
    for (size_t i = 0; i < demos.size(); i++) {
        RenderRequest request;
        request.info = demos[i];
        request.width = layout.cellWidth, request.height = layout.cellHeight, request.time = layout.time;
        RenderResult result;
        std::string why;
        int x, y;
        corner(i, x, y);
        if (RenderDemo(request, result, &why) && !result.image.Empty())
            Paste(result.image, sheet, x, y + kSheetLabelHeight);
        else if (failed)
            failed->push_back(demos[i]->id + ": " + why);
    }
    // The labels last, all in the core context: the demos switch contexts (clear-legacy needs the
    // compatibility profile), and the writer's GL objects must be made and deleted in one.
    if (!MakeHeadlessContextCurrent(Profile::Core, error)) return false;
    DebugText writer;
    for (size_t i = 0; i < demos.size(); i++) {
        Image label = Label(writer, demos[i]->id, layout.cellWidth, error);
        if (label.Empty()) return false;
        int x, y;
        corner(i, x, y);
        Paste(label, sheet, x, y);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return true;
}

}  // namespace abinitio

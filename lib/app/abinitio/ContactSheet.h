// ContactSheet.h: every demo's default picture, small and labelled with its id, in one grid image
// (`abinitio gallery --sheet FILE.png`; the README's docs/demos.png).
#pragma once
#include <string>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/Image.h"

namespace abinitio {

struct SheetLayout {
    int cellWidth = 160, cellHeight = 160;  // each demo's picture, in pixels
    int columns = 8;
    double time = 1;  // the demos' clock when rendered, as for the golden images
};

// Height of the label strip under each picture.
constexpr int kSheetLabelHeight = 14;

// Renders each demo's default variant into a grid, row by row from the top left, each picture with
// its id written under it. A demo that cannot render leaves its cell grey and is named in *failed.
// False with *error only when there is no OpenGL at all.
bool RenderContactSheet(const std::vector<const DemoInfo *> &demos, const SheetLayout &layout, Image &sheet,
                        std::vector<std::string> *failed, std::string *error);

}  // namespace abinitio

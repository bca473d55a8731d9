// Assets.h: finding the files the product ships (fonts, textures, meshes) wherever it runs from.
#pragma once
#include <string>

namespace abinitio {

// The path of an asset (e.g. "fonts/OpenSans-Regular.ttf"), looked for in $ABINITIO_ASSET_DIR, in an
// assets folder beside the executable or up to three folders above it, then in this source tree's
// assets; "" if none has it.
std::string FindAsset(const std::string &relativePath);

}  // namespace abinitio

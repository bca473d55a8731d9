// Assets.h: finding the files the product ships (fonts, textures, meshes) wherever it runs from:
// an installed copy (PREFIX/share/abinitio), the build tree (build/share/abinitio links to the
// source tree's assets/), or a student's program built against either.
#pragma once
#include <string>

namespace abinitio {

// The path of an asset (e.g. "fonts/OpenSans-Regular.ttf"), looked for in $ABINITIO_ASSET_DIR, in
// the folders given to AddAssetRoot, in share/abinitio or assets beside the executable or up to
// three folders above it, then in the share/abinitio of the prefix the library was built for; ""
// if none has it.
std::string FindAsset(const std::string &relativePath);

// Adds a folder for FindAsset to look in (the abinitio CMake package registers its share/abinitio
// in every program built with it); returns true, so it can initialise a static.
bool AddAssetRoot(const std::string &folder);

}  // namespace abinitio

// AssetRoot.cpp: compiled into every program built with the abinitio CMake package, so the program
// finds the package's fonts, textures and meshes (ABINITIO_PACKAGE_ASSET_DIR, set by the package).
#include "abinitio/Assets.h"

namespace {
[[maybe_unused]] const bool abinitio_package_assets = abinitio::AddAssetRoot(ABINITIO_PACKAGE_ASSET_DIR);
}

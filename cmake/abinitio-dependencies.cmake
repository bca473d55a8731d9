# What abinitio's targets need, found the way its own build finds them (pkg-config), and the
# abinitio_embed_text_files() function for embedding shaders and data. Shared by the installed
# package and the build tree's.
include(CMakeFindDependencyMacro)
find_dependency(PkgConfig)
foreach(spec "EPOXY epoxy" "GLFW glfw3" "EGL egl" "FREETYPE freetype2" "JPEG libjpeg" "PNG libpng")
  string(REPLACE " " ";" spec "${spec}")
  list(GET spec 0 prefix)
  list(GET spec 1 module)
  if(NOT TARGET PkgConfig::${prefix})
    pkg_check_modules(${prefix} IMPORTED_TARGET ${module})
    if(NOT ${prefix}_FOUND)
      set(abinitio_FOUND FALSE)
      set(abinitio_NOT_FOUND_MESSAGE
          "abinitio needs ${module} (pkg-config); on Debian: apt install libglfw3-dev libepoxy-dev libegl-dev libfreetype-dev libjpeg-dev libpng-dev")
      return()
    endif()
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/EmbedText.cmake)

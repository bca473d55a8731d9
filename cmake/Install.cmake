# Installing abinitio: headers, static libraries, the tool, its run-time assets, a CMake package
# (find_package(abinitio) -> abinitio::abinitio, from an install prefix or from this build tree), a
# pkg-config file, and `cpack -G DEB`. Included at the end of the top-level CMakeLists.txt.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ABINITIO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/abinitio)
set(ABINITIO_DATADIR ${CMAKE_INSTALL_DATADIR}/abinitio)

# In this repository the targets keep their names; outside they are abinitio::core, abinitio::gl,
# abinitio::app and the umbrella abinitio::abinitio. The 47 demos (abinitio_demos) stay out: a student's program has
# only its own.
set_target_properties(abinitio_core PROPERTIES EXPORT_NAME core)
set_target_properties(abinitio_gl PROPERTIES EXPORT_NAME gl)
set_target_properties(abinitio_app PROPERTIES EXPORT_NAME app)
add_library(abinitio_package INTERFACE)
set_target_properties(abinitio_package PROPERTIES EXPORT_NAME abinitio)
target_link_libraries(abinitio_package INTERFACE abinitio_app)

# The include folders set above name the source tree; inside the build they stay, installed they are
# PREFIX/include (abinitio/X.h) and PREFIX/include/abinitio/book (the book-style GLXtras.h, glad.h,
# ...: kept off the top of include/, where glad.h or glfw3.h would clash with other packages).
foreach(target abinitio_core abinitio_gl abinitio_app)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(wrapped)
  foreach(dir ${dirs})
    if(dir STREQUAL "${CMAKE_SOURCE_DIR}/lib/book")
      list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/abinitio/book>")
    else()
      list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>")
    endif()
  endforeach()
  list(APPEND wrapped "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${wrapped})
endforeach()

# Where the library looks for its assets last: the share/abinitio of the prefix it is built for (the
# .deb's /usr/share/abinitio). Installed programs look beside their executable first.
set_property(SOURCE ${CMAKE_SOURCE_DIR}/lib/core/abinitio/Assets.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             ABINITIO_INSTALL_ASSET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/abinitio")
# The build tree's share/abinitio is the source tree's assets, so build/abinitio and build/tests/*
# find them the way an installed bin/abinitio finds PREFIX/share/abinitio.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
if(NOT EXISTS ${CMAKE_BINARY_DIR}/share/abinitio)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/assets ${CMAKE_BINARY_DIR}/share/abinitio SYMBOLIC)
endif()

# --- what is installed ---
install(TARGETS abinitio_core abinitio_gl abinitio_app abinitio_package EXPORT abinitioTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS abinitio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lib/core/abinitio/ lib/gl/abinitio/ lib/app/abinitio/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/abinitio
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY lib/book/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/abinitio/book FILES_MATCHING PATTERN "*.h")
install(DIRECTORY assets/ DESTINATION ${ABINITIO_DATADIR})
install(EXPORT abinitioTargets NAMESPACE abinitio:: FILE abinitio-targets.cmake DESTINATION ${ABINITIO_CMAKE_DIR})
configure_package_config_file(cmake/abinitio-config.cmake.in ${CMAKE_BINARY_DIR}/install/abinitio-config.cmake
                              INSTALL_DESTINATION ${ABINITIO_CMAKE_DIR} PATH_VARS ABINITIO_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/abinitio-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/install/abinitio-config.cmake ${CMAKE_BINARY_DIR}/abinitio-config-version.cmake
              cmake/abinitio-dependencies.cmake cmake/EmbedText.cmake cmake/EmbedOne.cmake
              cmake/AssetRoot.cpp
        DESTINATION ${ABINITIO_CMAKE_DIR})

# pkg-config: abinitio.pc (the libraries, the include folders, the packages they need).
file(RELATIVE_PATH ABINITIO_PC_TO_PREFIX /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(cmake/abinitio.pc.in ${CMAKE_BINARY_DIR}/install/abinitio.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/install/abinitio.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- the build tree as a package too: -DCMAKE_PREFIX_PATH=/path/to/build ---
export(EXPORT abinitioTargets NAMESPACE abinitio:: FILE ${CMAKE_BINARY_DIR}/abinitio-targets.cmake)
configure_file(cmake/abinitio-build-config.cmake.in ${CMAKE_BINARY_DIR}/abinitio-config.cmake @ONLY)

# --- cpack -G DEB: a package that apt installs on Debian 12, with what it needs at run time and
# what a student's build of their own program needs (headers and static libraries are inside) ---
set(CPACK_PACKAGE_NAME abinitio)
set(CPACK_PACKAGE_VENDOR "abinitio")
set(CPACK_PACKAGE_CONTACT "abinitio maintainers <abinitio@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Library, demos and tool for the book Computer Graphics: Implementation and Explanation")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libglfw3, libepoxy0, libegl1, libgl1, libfreetype6, libjpeg62-turbo, libpng16-16, libstdc++6, libc6, libgcc-s1, \
libegl-mesa0 | libegl-vendor, libgl1-mesa-dri, \
libglfw3-dev, libepoxy-dev, libegl-dev, libgl-dev, libfreetype-dev, libstb-dev, libjpeg-dev, libpng-dev, pkg-config, cmake, g++")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb, ninja-build")
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
include(CPack)

# --- the install test: install, `abinitio new`, build against the install only, render, probe ---
if(ABINITIO_TESTS)
  add_test(NAME install.new_projects
           COMMAND ${CMAKE_SOURCE_DIR}/tests/install/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(install.new_projects PROPERTIES LABELS install SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# The browser build (issue 12): every demo in one WebAssembly program on WebGL2, through
# emscripten's GLFW port. Its own project beside the desktop one, which it leaves unchanged; it
# compiles the same library and demo sources. Configure with emcmake (./web.sh does all of it):
#   emcmake cmake -S web -B build-web/app -DFREETYPE_PREFIX=build-web/freetype
cmake_minimum_required(VERSION 3.18)
project(abinitio_web LANGUAGES C CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ is the browser build: configure it with emcmake (see ./web.sh)")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(FREETYPE_PREFIX "" CACHE PATH "FreeType built with emscripten (include/freetype2, lib/libfreetype.a)")
if(NOT EXISTS ${FREETYPE_PREFIX}/lib/libfreetype.a)
  message(FATAL_ERROR "no FreeType for emscripten in FREETYPE_PREFIX='${FREETYPE_PREFIX}' (./web.sh builds it)")
endif()
# stb is header-only: its folder alone (never the system's /usr/include, which is not emscripten's)
find_path(STB_INCLUDE_DIR stb_image.h PATHS /usr/include/stb NO_CMAKE_FIND_ROOT_PATH REQUIRED)

include(${ROOT}/cmake/EmbedText.cmake)

file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${ROOT}/lib/core/abinitio/*.cpp)
file(GLOB GL_SOURCES CONFIGURE_DEPENDS ${ROOT}/lib/gl/abinitio/*.cpp)
# the app layer without its desktop backends (GLFW window, EGL headless) and the tool's commands
set(APP_SOURCES ${ROOT}/lib/app/abinitio/Demo.cpp ${ROOT}/lib/app/abinitio/DemoRunner.cpp
                ${ROOT}/lib/app/abinitio/DebugText.cpp)
file(GLOB DEMO_SOURCES CONFIGURE_DEPENDS ${ROOT}/demos/ch*.cpp)
file(GLOB DEMO_SHADERS CONFIGURE_DEPENDS ${ROOT}/demos/shaders/*.glsl)
file(GLOB DEMO_DATA CONFIGURE_DEPENDS ${ROOT}/demos/data/*.txt)
embed_text_files(EMBEDDED_SOURCES ${DEMO_SHADERS} ${DEMO_DATA})

add_executable(abinitio ${CORE_SOURCES} ${GL_SOURCES} ${APP_SOURCES} ${DEMO_SOURCES} ${EMBEDDED_SOURCES}
                        WebMain.cpp)
# web/include first: its epoxy/gl.h is OpenGL ES 3.0 plus what the desktop code names
target_include_directories(abinitio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${ROOT}/lib/core ${ROOT}/lib/gl
                                            ${ROOT}/lib/app ${ROOT}/demos ${FREETYPE_PREFIX}/include/freetype2)
target_include_directories(abinitio SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(abinitio PRIVATE ABINITIO_STB_IMAGES_ONLY GLFW_INCLUDE_NONE
                                            ABINITIO_SOURCE_DIR="/")
target_compile_options(abinitio PRIVATE "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/compat.h" -Wall -Wno-unused-parameter -Wno-missing-field-initializers
                                        -Wno-deprecated-declarations)
target_link_libraries(abinitio PRIVATE ${FREETYPE_PREFIX}/lib/libfreetype.a)
# WebGL2 only; glMapBufferRange emulated (FULL_ES3); the assets at /assets in the program's files;
# -g2 keeps Debian's HTML minifier out of it (it crashes at -O2): the pages are our own anyway.
target_link_options(abinitio PRIVATE -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sFULL_ES3=1
                    -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,node
                    "--preload-file=${ROOT}/assets@/assets")

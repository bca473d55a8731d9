cmake_minimum_required(VERSION 3.18)
project(abinitio LANGUAGES CXX VERSION 0.1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)  # libjpeg-turbo and libpng: JPEG and PNG
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)    # reading, as they are made for hostile files
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

include(cmake/EmbedText.cmake)

# --- the library, in three layers: core (pure C++, no OpenGL), gl (the book's GL library: needs a
# current context, never opens one) and app (the only layer with GLFW and EGL: windows, the headless
# context, the demo loop and the tool's commands) ---
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS lib/core/abinitio/*.cpp)
add_library(abinitio_core STATIC ${CORE_SOURCES})
target_include_directories(abinitio_core PUBLIC lib/core)
target_include_directories(abinitio_core PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(abinitio_core PRIVATE PkgConfig::JPEG PkgConfig::PNG)

file(GLOB GL_SOURCES CONFIGURE_DEPENDS lib/gl/abinitio/*.cpp)
add_library(abinitio_gl STATIC ${GL_SOURCES})
target_include_directories(abinitio_gl PUBLIC lib/gl)
target_link_libraries(abinitio_gl PUBLIC abinitio_core PkgConfig::EPOXY PkgConfig::FREETYPE)
target_include_directories(abinitio_gl PRIVATE ${STB_INCLUDE_DIR})

file(GLOB APP_SOURCES CONFIGURE_DEPENDS lib/app/abinitio/*.cpp lib/book/*.cpp)
add_library(abinitio_app STATIC ${APP_SOURCES})
target_include_directories(abinitio_app PUBLIC lib/app)
# The book-style headers (GLXtras.h, VecMat.h, glad.h, ...): the book's printed code compiles
# unchanged through them, without the abinitio:: prefix. They sit on the app layer because the
# book's programs are GLFW programs.
target_include_directories(abinitio_app PUBLIC lib/book)
target_link_libraries(abinitio_app PUBLIC abinitio_gl PkgConfig::GLFW PkgConfig::EGL)
target_compile_definitions(abinitio_app PUBLIC GLFW_INCLUDE_NONE)
target_include_directories(abinitio_app PRIVATE ${STB_INCLUDE_DIR})  # stb_easy_font (DebugText)

# --- demos: one file each, self-registering; an OBJECT library so no registration is dropped. The
# kit (demos/kit/, namespace abinitio::kit) holds what several demos share ---
add_library(abinitio_kit INTERFACE)
target_include_directories(abinitio_kit INTERFACE demos)
target_link_libraries(abinitio_kit INTERFACE abinitio_gl)

file(GLOB DEMO_SOURCES CONFIGURE_DEPENDS demos/ch*.cpp)
file(GLOB DEMO_SHADERS CONFIGURE_DEPENDS demos/shaders/*.glsl)
file(GLOB DEMO_DATA CONFIGURE_DEPENDS demos/data/*.txt)
embed_text_files(EMBEDDED_SOURCES ${DEMO_SHADERS} ${DEMO_DATA})
add_library(abinitio_demos OBJECT ${DEMO_SOURCES} ${EMBEDDED_SOURCES})
target_link_libraries(abinitio_demos PUBLIC abinitio_app abinitio_kit)
target_compile_definitions(abinitio_demos PRIVATE ABINITIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# --- the tool ---
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS tool/*.cpp)
add_executable(abinitio ${TOOL_SOURCES})
target_link_libraries(abinitio PRIVATE abinitio_demos abinitio_app)

# --- `abinitio new`: the demos' sources, helpers, shaders, data and the project templates compiled
# into the tool (not the library), so a student's project starts from them without this repository ---
file(GLOB DEMO_KIT CONFIGURE_DEPENDS demos/kit/*.h)
file(GLOB NEW_TEMPLATES CONFIGURE_DEPENDS tool/templates/*)
abinitio_embed_text_files(NEW_DEMO_FILES NAME_PREFIX "source/demos/" ${DEMO_SOURCES})
abinitio_embed_text_files(NEW_KIT_FILES NAME_PREFIX "source/demos/kit/" ${DEMO_KIT})
abinitio_embed_text_files(NEW_SHADER_FILES NAME_PREFIX "source/demos/shaders/" ${DEMO_SHADERS})
abinitio_embed_text_files(NEW_DATA_FILES NAME_PREFIX "source/demos/data/" ${DEMO_DATA})
abinitio_embed_text_files(NEW_TEMPLATE_FILES NAME_PREFIX "template/" ${NEW_TEMPLATES})
set(NEW_INDEX "")  # the embedded sources' names, one a line, for `new` to search
foreach(file ${DEMO_SOURCES} ${DEMO_KIT} ${DEMO_SHADERS} ${DEMO_DATA})
  file(RELATIVE_PATH name ${CMAKE_SOURCE_DIR} ${file})
  string(APPEND NEW_INDEX "${name}\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/new/index.txt CONTENT "${NEW_INDEX}")
abinitio_embed_text_files(NEW_INDEX_FILE NAME_PREFIX "source/" ${CMAKE_BINARY_DIR}/new/index.txt)
target_sources(abinitio PRIVATE ${NEW_DEMO_FILES} ${NEW_KIT_FILES} ${NEW_SHADER_FILES} ${NEW_DATA_FILES}
               ${NEW_TEMPLATE_FILES} ${NEW_INDEX_FILE})

# --- the book's complete programs, as printed (book/programs/) ---
add_subdirectory(book/programs)

# --- tests and benchmarks ---
option(ABINITIO_TESTS "Build tests" ON)
option(ABINITIO_BENCH "Build benchmarks" ON)
if(ABINITIO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ABINITIO_BENCH)
  add_subdirectory(bench)
endif()
option(ABINITIO_FUZZ "Build the readers' libFuzzer harnesses (clang only; fuzz/run.sh)" OFF)
if(ABINITIO_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- install, the CMake package (installed and build tree), pkg-config, cpack -G DEB ---
include(cmake/Install.cmake)

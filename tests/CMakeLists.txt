# Three layers (magnum-style, named apart): cpu_tests need no GL; gl_tests render headless through
# EGL (pixel probes, golden images, the registry walk, events); the window tests (label window) open a
# GLFW window on Xvfb.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB CPU_TEST_SOURCES CONFIGURE_DEPENDS cpu/*.cpp)
add_executable(cpu_tests ${CPU_TEST_SOURCES})
target_link_libraries(cpu_tests PRIVATE abinitio_core GTest::gtest_main)
target_compile_definitions(cpu_tests PRIVATE ABINITIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# tinyobjloader, when installed, is the OBJ reader's test oracle (test_mesh_io.cpp)
find_package(tinyobjloader QUIET)
if(tinyobjloader_FOUND)
  target_link_libraries(cpu_tests PRIVATE tinyobjloader::tinyobjloader)
  target_compile_definitions(cpu_tests PRIVATE ABINITIO_HAVE_TINYOBJLOADER)
endif()
gtest_discover_tests(cpu_tests TEST_PREFIX "cpu." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# gl_tests: one file per demo (gl/demos/chNN_name_test.cpp), the GL library's tests (gl/lib/), the
# probe helpers they share (gl/probes/) and the harness (gl/Harness.*, gl/main.cpp).
file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS gl/*.cpp gl/demos/*.cpp gl/lib/*.cpp)
add_executable(gl_tests ${GL_TEST_SOURCES})
target_link_libraries(gl_tests PRIVATE abinitio_demos abinitio_app GTest::gtest)
target_include_directories(gl_tests PRIVATE common gl)
target_compile_definitions(gl_tests PRIVATE ABINITIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           ABINITIO_TOOL="$<TARGET_FILE:abinitio>")
add_dependencies(gl_tests abinitio)
gtest_discover_tests(gl_tests TEST_PREFIX "gl." DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS gl ENVIRONMENT "ABINITIO_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output")

# window_tests: the tool's real GLFW window on the test's own Xvfb (label window).
file(GLOB WINDOW_TEST_SOURCES CONFIGURE_DEPENDS gl/window/*.cpp)
add_executable(window_tests ${WINDOW_TEST_SOURCES} gl/Harness.cpp gl/main.cpp)
target_link_libraries(window_tests PRIVATE abinitio_demos abinitio_app GTest::gtest)
target_include_directories(window_tests PRIVATE common gl)
target_compile_definitions(window_tests PRIVATE ABINITIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           ABINITIO_TOOL="$<TARGET_FILE:abinitio>")
add_dependencies(window_tests abinitio)
gtest_discover_tests(window_tests TEST_PREFIX "window." DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS window ENVIRONMENT "ABINITIO_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output")

# The book's printed library calls, one file per chapter, compiled as printed (tests/book/).
file(GLOB BOOK_TEST_SOURCES CONFIGURE_DEPENDS book/*.cpp)
add_executable(book_tests ${BOOK_TEST_SOURCES})
target_link_libraries(book_tests PRIVATE abinitio_app GTest::gtest_main)
gtest_discover_tests(book_tests TEST_PREFIX "book." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS book)

# The book's complete programs (book/programs/), each run in a window on the test's own Xvfb and
# its pixels read back through Xlib; a never-drawn window is the negative control.
find_package(X11 REQUIRED)
add_executable(book_nothing_drawn book/programs/NothingDrawn.cpp)
target_link_libraries(book_nothing_drawn PRIVATE abinitio_app)
add_executable(book_programs_tests book/programs/programs_test.cpp book/programs/glad_test.cpp
                                   book/programs/XWindow.cpp)
target_link_libraries(book_programs_tests PRIVATE abinitio_app X11::X11 GTest::gtest_main)
target_include_directories(book_programs_tests PRIVATE common)
target_compile_definitions(book_programs_tests PRIVATE
                           ABINITIO_BOOK_PROGRAMS_DIR="${CMAKE_BINARY_DIR}/book/programs"
                           ABINITIO_NOTHING_DRAWN="$<TARGET_FILE:book_nothing_drawn>"
                           ABINITIO_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(book_programs_tests book_nothing_drawn ${BOOK_PROGRAM_TARGETS})
gtest_discover_tests(book_programs_tests TEST_PREFIX "book." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS book)
# They open windows too, so they also carry the label window (set once ctest has discovered them:
# gtest_discover_tests passes a single label only).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/book_programs_labels.cmake
     "set_tests_properties(\${book_programs_tests_TESTS} PROPERTIES LABELS \"book;window\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/book_programs_labels.cmake)

# The browser build (label web): each demo page of the site that ./web.sh builds, in headless
# Chromium, against `abinitio render`; skipped (with the reason) without the site or chromium.
set(ABINITIO_WEB_SITE "${CMAKE_SOURCE_DIR}/build-web/site" CACHE PATH "the site ./web.sh builds, for the web test")
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME web.pages COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/web/web_test.py
           --site ${ABINITIO_WEB_SITE} --tool $<TARGET_FILE:abinitio> --out ${CMAKE_BINARY_DIR}/test-output/web)
  set_tests_properties(web.pages PROPERTIES LABELS web SKIP_RETURN_CODE 77 TIMEOUT 1500)
endif()

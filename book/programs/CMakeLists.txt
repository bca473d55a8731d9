# The book's complete programs, as printed (one file each, named by chapter): each is its own
# executable against the library, through the book-style headers (glad.h, glfw3.h, GLXtras.h),
# built into build/book/programs/.
file(GLOB BOOK_PROGRAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(BOOK_PROGRAM_TARGETS "")
foreach(source ${BOOK_PROGRAM_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(book-${name} ${source})
  target_link_libraries(book-${name} PRIVATE abinitio_app)
  set_target_properties(book-${name} PROPERTIES OUTPUT_NAME ${name}
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/book/programs)
  # Sec. 2.3 prints a comment ending in a backslash (it continues onto a blank line, harmlessly);
  # the code stays as printed.
  target_compile_options(book-${name} PRIVATE -Wno-comment)
  list(APPEND BOOK_PROGRAM_TARGETS book-${name})
endforeach()
set(BOOK_PROGRAM_TARGETS ${BOOK_PROGRAM_TARGETS} PARENT_SCOPE)

# libFuzzer harnesses for the file readers (fuzz/run.sh configures, builds and runs them). Built
# only with clang and -DABINITIO_FUZZ=ON. The core library is compiled again here, apart from the
# normal build, with coverage and ASan+UBSan (every UBSan finding stops the run).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ABINITIO_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_library(abinitio_core_fuzz STATIC ${CORE_SOURCES})
target_include_directories(abinitio_core_fuzz PUBLIC ${CMAKE_SOURCE_DIR}/lib/core PRIVATE ${STB_INCLUDE_DIR})
target_compile_options(abinitio_core_fuzz PRIVATE -fsanitize=fuzzer-no-link ${FUZZ_SANITIZERS})
target_link_libraries(abinitio_core_fuzz PRIVATE PkgConfig::JPEG PkgConfig::PNG)

set(ABINITIO_FUZZERS obj stl scene bpt image events)
foreach(name ${ABINITIO_FUZZERS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${FUZZ_SANITIZERS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${FUZZ_SANITIZERS})
  target_link_libraries(fuzz_${name} PRIVATE abinitio_core_fuzz)
  list(APPEND fuzz_targets fuzz_${name})
endforeach()
add_custom_target(fuzzers DEPENDS ${fuzz_targets})

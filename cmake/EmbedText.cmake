# Embeds text files (shaders, data, sources) into a binary, registered under their names,
# regenerated whenever a file changes. Lookup at run time: EmbeddedText("raytrace.glsl").
#   abinitio_embed_text_files(OUT_VAR [NAME_PREFIX P] FILES...)  names each file P<file name>
# Installed with the abinitio CMake package, so students' programs embed their shaders the same way.
set(ABINITIO_EMBED_ONE ${CMAKE_CURRENT_LIST_DIR}/EmbedOne.cmake)

function(abinitio_embed_text_files OUT_VAR)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "NAME_PREFIX" "")
  set(outputs)
  foreach(file ${ARG_UNPARSED_ARGUMENTS})
    get_filename_component(file ${file} ABSOLUTE)
    get_filename_component(name ${file} NAME)
    set(name "${ARG_NAME_PREFIX}${name}")
    string(MAKE_C_IDENTIFIER ${name} ident)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded/${ident}.cpp)
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DNAME=${name} -DIDENT=${ident}
              -P ${ABINITIO_EMBED_ONE}
      DEPENDS ${file} ${ABINITIO_EMBED_ONE}
      COMMENT "Embedding ${name}")
    list(APPEND outputs ${out})
  endforeach()
  set(${OUT_VAR} ${outputs} PARENT_SCOPE)
endfunction()

# The name this repository's CMakeLists uses.
function(embed_text_files OUT_VAR)
  abinitio_embed_text_files(outputs ${ARGN})
  set(${OUT_VAR} ${outputs} PARENT_SCOPE)
endfunction()

# Embeds text files (shaders, data) into the binary as C strings named embedded_<stem>,
# regenerated whenever the file changes. Lookup at run time: EmbeddedText("raytrace.glsl").
function(embed_text_files OUT_VAR)
  set(outputs)
  foreach(file ${ARGN})
    get_filename_component(name ${file} NAME)
    string(MAKE_C_IDENTIFIER ${name} ident)
    set(out ${CMAKE_BINARY_DIR}/embedded/${ident}.cpp)
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DNAME=${name} -DIDENT=${ident}
              -P ${CMAKE_SOURCE_DIR}/cmake/EmbedOne.cmake
      DEPENDS ${file} ${CMAKE_SOURCE_DIR}/cmake/EmbedOne.cmake
      COMMENT "Embedding ${name}")
    list(APPEND outputs ${out})
  endforeach()
  set(${OUT_VAR} ${outputs} PARENT_SCOPE)
endfunction()

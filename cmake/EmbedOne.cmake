# Writes OUT: a translation unit that registers the text of IN under NAME.
file(READ ${IN} text)
file(WRITE ${OUT}
"// generated from ${NAME}; edit the source file, not this one\n"
"#include \"abinitio/Embedded.h\"\n"
"static const char text_${IDENT}[] = R\"ABINITIO_EMBED(${text})ABINITIO_EMBED\";\n"
"static abinitio::EmbeddedRegistrar reg_${IDENT}(\"${NAME}\", text_${IDENT});\n")

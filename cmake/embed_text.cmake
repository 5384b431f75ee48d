# Script mode helper of TaugaitEmbed.cmake: writes IN as a raw string literal into OUT.
file(READ ${IN} content)
string(FIND "${content}" ")taugait_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter used for embedding")
endif()
file(WRITE ${OUT}
  "// Generated from ${IN}; do not edit.\n#include <string_view>\n"
  "namespace taugait::embedded {\n"
  "std::string_view ${SYMBOL}() {\n"
  "  static constexpr char text[] = R\"taugait_embed(${content})taugait_embed\";\n"
  "  return {text, sizeof(text) - 1};\n}\n}\n")

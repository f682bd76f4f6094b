# Write the text of a rules file into a C++ header as one raw string literal, so the
# CLI carries its rules and works from any directory.
#   cmake -DIN=rules/block_algebra.txt -DOUT=.../blocks_rules_data.h -DNAME=symbol -P embed_rules.cmake
file(READ "${IN}" content)
string(FIND "${content}" ")sdomain_rules\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )sdomain_rules\"")
endif()
file(WRITE "${OUT}.tmp"
  "// Generated from ${IN} by engine/blocks/embed_rules.cmake; do not edit.\n"
  "#pragma once\n"
  "static const char ${NAME}[] = R\"sdomain_rules(${content})sdomain_rules\";\n")
file(RENAME "${OUT}.tmp" "${OUT}")

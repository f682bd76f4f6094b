target_sources(sdomain_engine PRIVATE
  blocks.cpp
  diagram.cpp
  loops.cpp
  mason.cpp
  parse_diagram.cpp
  reduction.cpp
  rules.cpp
  show.cpp
  solve.cpp)

sdomain_public_headers(
  blocks.h
  diagram.h
  loops.h
  mason.h
  parse_diagram.h
  reduction.h
  rules.h
  show.h
  solve.h)

# rules/block_algebra.txt is embedded at build time (regenerated when it changes), so the
# CLI works from any directory.
set(SDOMAIN_BLOCK_RULES ${PROJECT_SOURCE_DIR}/rules/block_algebra.txt)
set(SDOMAIN_BLOCK_RULES_H ${PROJECT_BINARY_DIR}/generated/blocks_rules_data.h)
add_custom_command(
  OUTPUT ${SDOMAIN_BLOCK_RULES_H}
  COMMAND ${CMAKE_COMMAND} -DIN=${SDOMAIN_BLOCK_RULES} -DOUT=${SDOMAIN_BLOCK_RULES_H}
          -DNAME=sdomain_block_algebra_rules -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_rules.cmake
  DEPENDS ${SDOMAIN_BLOCK_RULES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_rules.cmake
  COMMENT "Embedding rules/block_algebra.txt"
  VERBATIM)
add_custom_target(sdomain_blocks_rules DEPENDS ${SDOMAIN_BLOCK_RULES_H})
add_dependencies(sdomain_engine sdomain_blocks_rules)

# engine/laplace: the Laplace rule engine (reads rules/), forward transforms, the exact
# inverse by partial fractions, limit theorems, and ODEs.
target_sources(sdomain_engine PRIVATE
  forward.cpp
  forward_verify.cpp
  inverse.cpp
  inverse_steps.cpp
  inverse_terms.cpp
  modes.cpp
  ode.cpp
  partial_fractions.cpp
  rational_factor.cpp
  rule_match.cpp
  rules.cpp)

sdomain_public_headers(
  forward.h
  inverse.h
  modes.h
  ode.h
  partial_fractions.h
  rational_factor.h
  rule_match.h
  rules.h)

# The rules are data (rules/laplace.txt), compiled into the binary so the CLI works from any
# directory: the file becomes a string in a generated source. Editing it re-runs this
# configure step on the next build.
set(SDOMAIN_LAPLACE_RULES_FILE ${PROJECT_SOURCE_DIR}/rules/laplace.txt)
file(READ ${SDOMAIN_LAPLACE_RULES_FILE} SDOMAIN_LAPLACE_RULES_TEXT)
string(FIND "${SDOMAIN_LAPLACE_RULES_TEXT}" ")sdomain_rules" SDOMAIN_LAPLACE_RULES_BAD)
if(NOT SDOMAIN_LAPLACE_RULES_BAD EQUAL -1)
  message(FATAL_ERROR "rules/laplace.txt must not contain ')sdomain_rules'")
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/laplace_rules_data.cpp.in
               ${PROJECT_BINARY_DIR}/generated/laplace_rules_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SDOMAIN_LAPLACE_RULES_FILE})
target_sources(sdomain_engine PRIVATE ${PROJECT_BINARY_DIR}/generated/laplace_rules_data.cpp)

# Routh-Hurwitz: the array with its special cases, exact root counts, stability
# conditions and gain ranges (DESIGN.md §3 routh/stability, §6).
target_sources(sdomain_engine PRIVATE
  algebraic.cpp
  hidden_modes.cpp
  hurwitz.cpp
  isolation.cpp
  conditions.cpp
  one_parameter.cpp
  routh.cpp
  stable_set.cpp
  two_parameter.cpp
  root_count.cpp
  routh_table.cpp
  fast_count.cpp
  batch_hurwitz.cpp)

sdomain_public_headers(
  algebraic.h
  hidden_modes.h
  hurwitz.h
  isolation.h
  conditions.h
  one_parameter.h
  routh.h
  stable_set.h
  two_parameter.h
  root_count.h
  routh_table.h
  fast_count.h
  batch_hurwitz.h)

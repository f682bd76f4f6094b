# Frequency domain: G(jw) exactly, margins (also with a symbolic gain), Nyquist counts
# without sampling, Bode asymptotes (DESIGN.md §3 freq/margins/nyquist/bode, §6).
target_sources(sdomain_engine PRIVATE
  open_loop.cpp
  phase.cpp
  crossings.cpp
  nyquist.cpp
  margins.cpp
  freq.cpp
  freq_symbolic.cpp
  bode.cpp
  verify.cpp)

sdomain_public_headers(
  open_loop.h
  phase.h
  crossings.h
  nyquist.h
  margins.h
  freq.h
  freq_symbolic.h
  bode.h
  verify.h)

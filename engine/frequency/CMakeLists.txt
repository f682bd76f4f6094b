# Frequency domain: G(jw) exactly, margins (also with a symbolic gain), Nyquist counts
# without sampling, Bode asymptotes (DESIGN.md §3 freq/margins/nyquist/bode, §6).
set(SDOMAIN_FREQUENCY_SOURCES)
set(SDOMAIN_FREQUENCY_HEADERS)
# each module adds itself here
list(APPEND SDOMAIN_FREQUENCY_SOURCES bode.cpp)
list(APPEND SDOMAIN_FREQUENCY_HEADERS bode.h)
if(SDOMAIN_FREQUENCY_SOURCES)
  target_sources(sdomain_engine PRIVATE ${SDOMAIN_FREQUENCY_SOURCES})
  sdomain_public_headers(${SDOMAIN_FREQUENCY_HEADERS})
endif()

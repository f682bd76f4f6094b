# Time responses, transient specifications and steady-state errors (issue 5): closed-form
# responses through engine/laplace, first/second-order identification, specs on the exact
# closed form, system type and error constants, dominant poles.
target_sources(sdomain_engine PRIVATE
  decide.cpp
  identify.cpp
  mode_sum.cpp
  poles.cpp
  signals.cpp
  specs.cpp
  steady_state.cpp
  time_response.cpp
  transient.cpp)

sdomain_public_headers(
  brent.inl
  decide.h
  identify.h
  mode_sum.h
  poles.h
  signals.h
  specs.h
  steady_state.h
  time_response.h
  transient.h)

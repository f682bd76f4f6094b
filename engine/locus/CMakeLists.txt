# Root locus (issue 6): exact construction rules, branch tracing, the angle and magnitude
# criteria at a point.
target_sources(sdomain_engine PRIVATE
  assignment.cpp
  criterion.cpp
  locus.cpp
  steps.cpp
  loop.cpp
  quadratic.cpp
  rules.cpp
  trace.cpp)

sdomain_public_headers(
  assignment.h
  criterion.h
  locus.h
  steps.h
  loop.h
  quadratic.h
  rules.h
  trace.h)

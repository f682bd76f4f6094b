# Design from specifications (issue 17): the gain for a damping ratio on the zeta-ray (and the
# circle of wn, the line of sigma), for a closed-loop pole, admissible gains for a set of
# specifications, Ziegler-Nichols from the exact critical gain, lead/lag compensators and PID
# stabilising regions.
target_sources(sdomain_engine PRIVATE zeta_ray.cpp admissible.cpp spec_check.cpp
                                      ziegler_nichols.cpp compensator.cpp pid_region.cpp)
sdomain_public_headers(zeta_ray.h admissible.h spec_check.h ziegler_nichols.h compensator.h
                       pid_region.h)

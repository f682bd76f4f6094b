# Design from specifications (issue 17): the gain for a damping ratio on the zeta-ray and the
# gain for a closed-loop pole, exactly.
target_sources(sdomain_engine PRIVATE zeta_ray.cpp compensator.cpp)
sdomain_public_headers(zeta_ray.h compensator.h)

# Design from specifications (issue 17): the gain for a damping ratio on the zeta-ray and the
# gain for a closed-loop pole, exactly.
target_sources(sdomain_engine PRIVATE zeta_ray.cpp)
sdomain_public_headers(zeta_ray.h)
# PID stabilising sets (issue 17 item 5): the (Kp, Ki) or (Kp, Kd) region, its boundary curves.
target_sources(sdomain_engine PRIVATE pid_region.cpp)
sdomain_public_headers(pid_region.h)

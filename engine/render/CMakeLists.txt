target_sources(sdomain_engine PRIVATE
  json_support.cpp
  report.cpp
  tf_render.cpp)

sdomain_public_headers(
  options.h
  report.h
  tf_render.h)

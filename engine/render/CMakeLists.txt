# One writer file per area (<area>_render.cpp) plus the shared report/JSON support.
file(GLOB SDOMAIN_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(sdomain_engine PRIVATE ${SDOMAIN_RENDER_SOURCES})

file(GLOB SDOMAIN_RENDER_HEADERS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM SDOMAIN_RENDER_HEADERS json_support.h) # private
sdomain_public_headers(${SDOMAIN_RENDER_HEADERS})

# Offline rendering: an engine on its simulated clock recorded frame by frame, and everything
# `coverbal render` writes (speech.wav, animation.bvh, animation.glb, timeline.json, timeline.svg, the viewer).
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
coverbal_module(render WRITERS SOURCES ${render_sources} DEPS production io avatar LIBS nlohmann_json::nlohmann_json)

# Writers and readers of the file formats users' tools open (BVH, WAV, glTF, timeline JSON, SVG).
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(io_sources)
  coverbal_module(io WRITERS SOURCES ${io_sources} DEPS body LIBS nlohmann_json::nlohmann_json)
endif()

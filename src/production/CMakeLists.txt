# The production layer: chunks on blackboards, the gesture planner, the scheduler, the engine.
file(GLOB production_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
coverbal_module(production SOURCES ${production_sources} DEPS body ik motor murml speech face bml
  LIBS nlohmann_json::nlohmann_json Threads::Threads)

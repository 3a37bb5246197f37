# Objective statistics of a render, read back from its files (`coverbal eval`).
coverbal_module(eval WRITERS SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/render_eval.cpp DEPS io body
                LIBS nlohmann_json::nlohmann_json)

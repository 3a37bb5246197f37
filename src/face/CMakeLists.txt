# The face: viseme track with co-articulation, jaw, brow raises on accents, blinks, expressions.
coverbal_module(face SOURCES face_model.cpp face_plan.cpp DEPS speech body LIBS nlohmann_json::nlohmann_json)

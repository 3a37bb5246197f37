coverbal_module(body SOURCES limits.cpp pose.cpp skeleton.cpp torso_hull.cpp LIBS nlohmann_json::nlohmann_json)

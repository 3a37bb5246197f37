coverbal_module(ik SOURCES arm_ik.cpp arm_sampling.cpp DEPS body LIBS nlohmann_json::nlohmann_json)

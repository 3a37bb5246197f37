# Motor control (Kopp & Wachsmuth 2004, "Gesture Motor Control", "Formation of Arm Trajectories"):
# guiding strokes, B-spline wrist trajectories, local motor programs and the motor control programs running them.
coverbal_module(motor
  SOURCES agent.cpp arm_mcp.cpp bspline.cpp events.cpp guiding_stroke.cpp head_mcp.cpp joint_channels.cpp
          keyframe_mcp.cpp motor_params.cpp stroke_json.cpp torso.cpp tracks.cpp trajectory.cpp
  DEPS body ik
  LIBS nlohmann_json::nlohmann_json)

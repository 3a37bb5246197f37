# Motor control (Kopp & Wachsmuth 2004, "Gesture Motor Control", "Formation of Arm Trajectories"):
# guiding strokes, B-spline wrist trajectories, local motor programs and the motor control programs running them.
coverbal_module(motor
  SOURCES bspline.cpp guiding_stroke.cpp stroke_json.cpp torso.cpp trajectory.cpp
  DEPS body
  LIBS nlohmann_json::nlohmann_json)

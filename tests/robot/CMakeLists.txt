# Tests of the RRP robot of the paper (models/robot-rrp) against an independent recursive
# Newton-Euler inverse dynamics written from the reference page (rnea.h).
ergon_add_test(robot_tests
  SOURCES
    rnea.cpp
    rnea_test.cpp
    tip_test.cpp
    efforts_test.cpp
    forward_dynamics_test.cpp
    tip_sensor_test.cpp
    diagram_test.cpp
  DEPS Ergon::sim Eigen3::Eigen
  LABELS robot
  TIMEOUT 600)

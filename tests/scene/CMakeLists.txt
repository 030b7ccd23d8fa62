# Tests of libs/scene, one file per source file, and the robot's visual script
# (models/robot-rrp/robot.visual) against the reference robot.
ergon_add_test(scene_tests
  SOURCES
    script_parser_test.cpp
    pose_test.cpp
    ball_free_joint_test.cpp
    part_mesh_test.cpp
    robot_script_test.cpp
    framing_test.cpp
  DEPS Ergon::scene)

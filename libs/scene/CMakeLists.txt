# Scene core (no Qt, no VTK): visual scripts (docs/visual-script.md), their parser, and the
# scene kinematics (joint motions, link and part placements, tip) used by ergon-visual.
ergon_add_library(scene
  SOURCES
    src/script_parser.cpp
    src/pose.cpp
    src/joint_values.cpp
    src/part_mesh.cpp
    src/framing.cpp
  DEPS Ergon::geometry Eigen3::Eigen)

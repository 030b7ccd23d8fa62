# Tests of libs/urdf: the reader against hand-computed frames and its error messages, and
# imported robots against independent oracles: orocos KDL (kinematics and inverse dynamics from
# the same numbers) and MuJoCo (which reads the same URDF).
ergon_add_test(urdf_tests
  SOURCES
    urdf_reader_test.cpp
  DEPS Ergon::urdf)

# The scene from a model (ergon visual-script) against the paper's robot and hand-computed frames.
ergon_add_test(urdf_scene_tests
  SOURCES
    model_scene_test.cpp
  DEPS Ergon::urdf Ergon::scene)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
ergon_add_test(urdf_oracle_tests
  SOURCES
    kdl_oracle_test.cpp
    visual_script_test.cpp
    import_command_test.cpp
  DEPS Ergon::urdf Ergon::sim Ergon::scene PkgConfig::OROCOS_KDL
  LABELS robot
  TIMEOUT 600)

find_package(mujoco CONFIG REQUIRED)
ergon_add_test(urdf_mujoco_tests
  SOURCES
    mujoco_oracle_test.cpp
  DEPS Ergon::urdf Ergon::sim mujoco::mujoco
  LABELS robot
  TIMEOUT 600)

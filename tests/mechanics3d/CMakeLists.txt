# Tests of the mechanics3d example models (models/mechanics3d-examples) built from the 3D
# mechanics library: conservation laws, independent integrations, canonical files.
ergon_add_test(mechanics3d_tests
  SOURCES
    double_pendulum_test.cpp
    four_bar_test.cpp
    slider_crank_test.cpp
    tumbling_body_test.cpp
    model_files_test.cpp
    cylindrical_test.cpp
    force_torque_test.cpp
    sensors_test.cpp
    free_test.cpp
    hinge_loop_test.cpp
  DEPS Ergon::sim Eigen3::Eigen
  LABELS mechanics3d
  TIMEOUT 600)

# The spherical and universal joints against MuJoCo (the packaged libmujoco-dev), which
# integrates the same bodies on its own ball and hinge joints.
find_package(mujoco CONFIG REQUIRED)
ergon_add_test(mechanics3d_mujoco_tests
  SOURCES
    spherical_test.cpp
    universal_test.cpp
  DEPS Ergon::sim Ergon::base mujoco::mujoco
  LABELS mechanics3d
  TIMEOUT 600)

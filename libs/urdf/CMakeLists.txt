# URDF import (no Qt, no VTK): the reader (tinyxml2) and the robot description with its frame
# mathematics; the writers of a .bgm model (mechanics3d library) and of a visual script; the
# scene of a model built from the mechanics3d library (its robot description from the model).
find_package(tinyxml2 CONFIG REQUIRED)
ergon_add_library(urdf
  SOURCES
    src/robot.cpp
    src/names.cpp
    src/urdf_reader.cpp
    src/joint_motion.cpp
    src/bgm_writer.cpp
    src/visual_writer.cpp
    src/urdf_import.cpp
    src/model_scene.cpp
  DEPS Ergon::base Ergon::model Ergon::expr Ergon::dae Ergon::scene Eigen3::Eigen
  PRIVATE_DEPS tinyxml2::tinyxml2)

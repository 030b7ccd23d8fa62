ergon_add_library(dae
  SOURCES
    src/equation_system.cpp
    src/unknown_names.cpp
    src/flatten.cpp
    src/bundle_lowering.cpp
    src/element_laws.cpp
    src/reduction.cpp
    src/structure.cpp
    src/compiled_dae.cpp
    src/causality.cpp
    src/index_reduction.cpp
    src/pivoted_qr_quality.cpp
    src/model_build.cpp
    src/solved_events.cpp
    src/start_values.cpp
    src/equation_listing.cpp
  DEPS Ergon::model Ergon::expr Ergon::solver Eigen3::Eigen Threads::Threads)

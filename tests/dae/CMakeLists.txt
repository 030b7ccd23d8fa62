# Tests of libs/dae (and of libs/sim, in simulation_test.cpp), one file per source file.
ergon_add_test(dae_tests
  SOURCES
    flatten_test.cpp
    reduction_test.cpp
    structure_test.cpp
    causality_test.cpp
    index_reduction_test.cpp
    pivoted_qr_quality_test.cpp
    state_choice_test.cpp
    compiled_dae_test.cpp
    simulation_test.cpp
    definitions_test.cpp
    matrix_signals_test.cpp
    bundle_lowering_test.cpp
    element_laws_test.cpp
    vector_outputs_test.cpp
    literal_values_test.cpp
    table_interpolation_test.cpp
    model_build_test.cpp
    unknown_names_test.cpp
    text_order_test.cpp
  DEPS Ergon::sim Eigen3::Eigen)
# Private parts tested directly: the state selection's quality (pivoted_qr_quality.h) and the
# flattening's sort key (text_order.h).
target_include_directories(dae_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/dae/src)

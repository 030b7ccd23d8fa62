# Unit tests of libs/expr, one file per source file.
ergon_add_test(expr_tests
  SOURCES
    parser_test.cpp
    builders_test.cpp
    graph_test.cpp
    linear_form_test.cpp
    leaf_form_test.cpp
    differentiate_test.cpp
    partials_test.cpp
    evaluate_test.cpp
    tape_test.cpp
    resolve_test.cpp
    table_test.cpp
    cubic_table_test.cpp
    discontinuities_test.cpp
    held_relations_test.cpp
    matrix_expression_test.cpp
    node_test.cpp
    open_hash_map_test.cpp
    node_pool_test.cpp
    deep_tree_test.cpp
    recipe_trace_test.cpp
    tape_recipe_test.cpp
  DEPS Ergon::expr Eigen3::Eigen)
# The private open-addressing map and node pool are tested directly.
target_include_directories(expr_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/expr/src)

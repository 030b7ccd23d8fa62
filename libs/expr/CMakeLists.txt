# Expressions: trees, parser, symbolic differentiation, direct evaluation and tapes.
ergon_add_library(expr
  SOURCES
    src/builders.cpp
    src/recipe_trace.cpp
    src/graph.cpp
    src/graph_rewrite.cpp
    src/leaf_form.cpp
    src/linear_form.cpp
    src/node_pool.cpp
    src/parser.cpp
    src/resolve.cpp
    src/differentiate.cpp
    src/table.cpp
    src/evaluate.cpp
    src/discontinuities.cpp
    src/matrix_expression.cpp
    src/tape.cpp
  DEPS Ergon::base tsl::robin_map)

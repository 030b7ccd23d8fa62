ergon_add_library(sim
  SOURCES src/simulation.cpp
  DEPS Ergon::dae Ergon::solver)

ergon_add_library(sweep
  SOURCES
    src/sweep_plan.cpp
    src/sweep.cpp
    src/sweep_directory.cpp
    src/thread_sweep.cpp
    src/csv_compare.cpp
  DEPS Ergon::sim Threads::Threads)

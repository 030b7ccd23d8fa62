ergon_add_library(sim
  SOURCES
    src/simulation.cpp
    src/model_events.cpp
    src/visual_link.cpp
    src/peer_thread.cpp
  DEPS Ergon::dae Ergon::solver Ergon::ipc Threads::Threads)

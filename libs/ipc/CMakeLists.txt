# The IPC protocol between a simulation and an external visualizer (docs/protocol.md): two
# FIFOs in a private directory, line-based ASCII messages. POSIX and the standard library only.
ergon_add_library(ipc
  SOURCES
    src/error_code.cpp
    src/message.cpp
    src/status.cpp
    src/posix_util.cpp
    src/line_channel.cpp
    src/pipe_directory.cpp
    src/simulation_endpoint.cpp
    src/visual_event.cpp
    src/visual_endpoint.cpp
    src/child_process.cpp
    src/session_owner.cpp
  DEPS Ergon::base Threads::Threads)

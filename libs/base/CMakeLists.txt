ergon_add_library(base
  SOURCES src/display.cpp src/file_io.cpp
  DEPS Threads::Threads)

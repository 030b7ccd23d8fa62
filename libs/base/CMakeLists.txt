ergon_add_library(base
  SOURCES src/display.cpp src/file_io.cpp src/number_text.cpp
  DEPS Threads::Threads)

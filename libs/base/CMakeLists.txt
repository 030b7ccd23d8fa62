ergon_add_library(base
  SOURCES src/display.cpp src/file_io.cpp src/large_page_heap.cpp
  DEPS Threads::Threads)

ergon_add_library(base SOURCES src/file_io.cpp)

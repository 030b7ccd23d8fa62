ergon_add_library(edit
  SOURCES
    src/session.cpp
    src/commands.cpp
  DEPS Ergon::model)

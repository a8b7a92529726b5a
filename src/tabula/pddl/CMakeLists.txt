tabula_add_library(pddl SOURCES lexer.cpp parser.cpp writer.cpp instantiate.cpp derived.cpp
  PRIVATE_DEPS tabula::common)

tabula_add_library(pddl SOURCES ast.cpp lexer.cpp parser.cpp writer.cpp instantiate.cpp derived.cpp
  PRIVATE_DEPS tabula::common)

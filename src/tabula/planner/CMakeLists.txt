tabula_add_library(planner
  SOURCES
    task.cpp state.cpp axioms.cpp grounding.cpp
    search.cpp state_registry.cpp
    heuristic.cpp heuristics/relaxed_task.cpp heuristics/blind.cpp heuristics/hmax.cpp
    heuristics/lmcut.cpp heuristics/ff.cpp
    pruning.cpp stubborn_sets.cpp plan.cpp validator.cpp planner.cpp
  DEPS tabula::pddl
  PRIVATE_DEPS Threads::Threads)

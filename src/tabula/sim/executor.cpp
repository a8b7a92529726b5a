#include "tabula/sim/executor.hpp"

namespace tabula::sim {

const char* to_string(Phase phase) {
  switch (phase) {
    case Phase::Approach:
      return "approach";
    case Phase::Contact:
      return "contact";
    case Phase::Close:
      return "close";
    case Phase::Lift:
      return "lift";
  }
  return "approach";
}

const char* to_string(ObjectResult result) {
  switch (result) {
    case ObjectResult::Removed:
      return "removed";
    case ObjectResult::Moved:
      return "moved";
    case ObjectResult::Dropped:
      return "dropped";
    case ObjectResult::FellOff:
      return "fell off the table";
    case ObjectResult::GraspFailed:
      return "grasp failed";
    case ObjectResult::Unmoved:
      return "did not move";
  }
  return "moved";
}

}  // namespace tabula::sim

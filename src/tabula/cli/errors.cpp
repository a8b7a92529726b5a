#include "errors.hpp"

#include "exit_codes.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/kinematics/robot_model.hpp"
#include "tabula/perception/point_cloud.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::cli {

std::optional<MappedError> map_geometry_exception(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const clearing::ExternalPlannerError& e) {
    return MappedError{kExternalPlannerFailed, e.what()};
  } catch (const scene::SceneError& e) {
    return MappedError{kInputError, e.what()};
  } catch (const kinematics::RobotModelError& e) {
    return MappedError{kInputError, e.what()};
  } catch (const perception::CloudError& e) {  // unreadable, empty or all-NaN clouds
    return MappedError{kInputError, e.what()};
  } catch (const perception::PclModuleError& e) {  // an incomplete installation, not a bug
    return MappedError{kInternalError, e.what()};
  } catch (...) {
    return std::nullopt;  // mapped in error_mapping.cpp
  }
}

int report_exception(const std::string& command, const std::exception_ptr& error) {
  return report_exception(command, error, map_geometry_exception);
}

}  // namespace tabula::cli

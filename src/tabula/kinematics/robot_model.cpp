#include "tabula/kinematics/robot_model.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <limits>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "robot_model_impl.hpp"
#include "tabula/common/data_path.hpp"

namespace tabula::kinematics {
namespace {

constexpr double kContinuousJointRange = 2 * std::numbers::pi;  ///< ± this for continuous joints
constexpr const char* kRobotsDirectory = "robots";
constexpr const char* kUrdfExtension = ".urdf";

RobotModelError error_in(const std::string& source, const std::string& message) {
  return RobotModelError(source + ": " + message);
}

std::string joint_context(const urdf::Joint& joint) { return "joint '" + joint.name + "'"; }

/// urdfdom reports why a parse failed through console_bridge (to stderr by default); while we
/// parse, its messages are captured instead, and the first error becomes part of ours.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) {
      first_error_ = text;
    }
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

/// console_bridge's handler is process-wide: parses are serialised and the previous handler is
/// put back whatever happens.
urdf::ModelInterfaceSharedPtr parse_capturing_errors(const std::string& urdf_xml,
                                                     std::string& first_error) {
  static std::mutex parse_mutex;
  const std::lock_guard<std::mutex> lock(parse_mutex);
  CapturingOutputHandler capture;
  struct RestoreHandler {
    console_bridge::OutputHandler* previous;
    ~RestoreHandler() { console_bridge::useOutputHandler(previous); }
  } restore{console_bridge::getOutputHandler()};
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {  // some malformed attributes throw instead of logging
    model.reset();
    if (capture.first_error().empty()) first_error = e.what();
  }
  if (first_error.empty()) first_error = capture.first_error();
  return model;
}

/// Why urdfdom rejected the text: our own words for the common mistakes (malformed XML, a
/// revolute or prismatic joint without <limit>), urdfdom's otherwise.
std::string diagnose_invalid_urdf(const std::string& urdf_xml, const std::string& urdfdom_error) {
  TiXmlDocument document;
  document.Parse(urdf_xml.c_str());
  if (document.Error()) {
    return "not a valid URDF: XML error at line " + std::to_string(document.ErrorRow()) + ": " +
           document.ErrorDesc();
  }
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) return "not a valid URDF: no <robot> element";
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* type = joint->Attribute("type");
    const char* name = joint->Attribute("name");
    if (type == nullptr || name == nullptr) continue;
    const std::string joint_type = type;
    if ((joint_type == "revolute" || joint_type == "prismatic") &&
        joint->FirstChildElement("limit") == nullptr) {
      return "joint '" + std::string(name) + "': " + joint_type + " joint without <limit>";
    }
  }
  return urdfdom_error.empty() ? "not a valid URDF" : "not a valid URDF: " + urdfdom_error;
}

KDL::Frame to_kdl(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  const urdf::Vector3& p = pose.position;
  return KDL::Frame(KDL::Rotation::Quaternion(r.x, r.y, r.z, r.w), KDL::Vector(p.x, p.y, p.z));
}

/// The joints from the root link down to `tool_link`, root first.
std::vector<urdf::JointConstSharedPtr> joints_to(const urdf::ModelInterface& model,
                                                 const std::string& tool_link,
                                                 const std::string& source) {
  urdf::LinkConstSharedPtr link = model.getLink(tool_link);
  if (!link) throw error_in(source, "unknown tool link '" + tool_link + "'");
  std::vector<urdf::JointConstSharedPtr> joints;
  for (; link->getParent(); link = link->getParent()) joints.push_back(link->parent_joint);
  std::reverse(joints.begin(), joints.end());
  return joints;
}

/// Appends the segment of `joint` to the chain, and for a moving joint its name and limits.
void add_joint(const urdf::Joint& joint, const std::string& source, RobotModel::Impl& impl) {
  const KDL::Frame X_parent_child = to_kdl(joint.parent_to_joint_origin_transform);
  if (joint.type == urdf::Joint::FIXED) {
    impl.chain.addSegment(KDL::Segment(joint.child_link_name,
                                       KDL::Joint(joint.name, KDL::Joint::Fixed), X_parent_child));
    return;
  }
  const bool revolute =
      joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
  if (!revolute && joint.type != urdf::Joint::PRISMATIC) {
    const std::string type = joint.type == urdf::Joint::FLOATING ? "floating"
                             : joint.type == urdf::Joint::PLANAR ? "planar"
                                                                 : "unknown";
    throw error_in(source, joint_context(joint) + ": " + type +
                               " joint in the chain (only revolute, continuous, prismatic and "
                               "fixed joints are supported)");
  }
  if (joint.mimic)
    throw error_in(source, joint_context(joint) + ": mimic joints are not supported");
  const KDL::Vector axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (axis.Norm() == 0) throw error_in(source, joint_context(joint) + ": zero <axis>");
  // The joint turns (or slides) about its axis through the child frame's origin, the axis given
  // in the child frame: in the parent frame, about X_parent_child.M * axis at X_parent_child.p.
  const KDL::Vector axis_in_parent = X_parent_child.M * (axis / axis.Norm());
  const KDL::Joint kdl_joint(joint.name, X_parent_child.p, axis_in_parent,
                             revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
  impl.chain.addSegment(KDL::Segment(joint.child_link_name, kdl_joint, X_parent_child));

  JointLimits limits;
  if (joint.type == urdf::Joint::CONTINUOUS) {
    limits = {-kContinuousJointRange, kContinuousJointRange};
  } else {
    if (!joint.limits) {  // urdfdom rejects this already; kept for safety
      throw error_in(source, joint_context(joint) + ": " + (revolute ? "revolute" : "prismatic") +
                                 " joint without <limit>");
    }
    limits = {joint.limits->lower, joint.limits->upper};
    if (!(limits.lower <= limits.upper)) {
      std::ostringstream message;
      message << joint_context(joint) << ": lower limit " << limits.lower << " above upper limit "
              << limits.upper;
      throw error_in(source, message.str());
    }
  }
  impl.joint_names.push_back(joint.name);
  impl.limits.push_back(limits);
  impl.revolute.push_back(revolute);
}

/// p_B of the first moving joint's axis origin, and the sum of what follows it: each later
/// segment moves its child origin by a fixed length (a turning joint's axis passes through
/// the child origin), each prismatic joint by at most its largest |limit|.
void compute_reach(RobotModel::Impl& impl) {
  KDL::Frame X_B_parent = KDL::Frame::Identity();
  bool after_first_joint = false;
  int joint_index = 0;
  double reach = 0;
  KDL::Frame after_last_joint = KDL::Frame::Identity();  // T in the last moving joint's child
  for (const KDL::Segment& segment : impl.chain.segments) {
    const bool moving = segment.getJoint().getType() != KDL::Joint::Fixed;
    if (!after_first_joint && moving) {
      const KDL::Vector p = X_B_parent * segment.getJoint().JointOrigin();
      impl.p_B_first_joint = geometry::Vec3(p.x(), p.y(), p.z());
      after_first_joint = true;
    } else if (after_first_joint) {
      reach += segment.pose(0).p.Norm();
    }
    if (moving) {
      if (!impl.revolute[static_cast<std::size_t>(joint_index)]) {
        const JointLimits& limits = impl.limits[static_cast<std::size_t>(joint_index)];
        reach += std::max(std::abs(limits.lower), std::abs(limits.upper));
      }
      ++joint_index;
      // So far the bound on the last moving joint's origin; the fixed links after it follow.
      impl.wrist_bound = reach;
      after_last_joint = KDL::Frame::Identity();
    } else {
      after_last_joint = after_last_joint * segment.pose(0);
    }
    X_B_parent = X_B_parent * segment.pose(0);
  }
  impl.reach_bound = reach;
  // A turning joint's axis passes through its child origin, so that origin is fixed in T.
  const KDL::Vector p = after_last_joint.Inverse().p;
  impl.p_T_wrist = geometry::Vec3(p.x(), p.y(), p.z());
  const bool last_turns = !impl.revolute.empty() && impl.revolute.back();
  if (!last_turns) impl.wrist_bound = std::numeric_limits<double>::infinity();  // no such point
}

std::string bundled_models() {
  std::vector<std::string> models;
  try {
    const std::filesystem::path directory = common::data_file(kRobotsDirectory);
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
      if (entry.path().extension() == kUrdfExtension)
        models.push_back(entry.path().stem().string());
    }
  } catch (const std::exception&) {  // no robots directory: say so below
  }
  std::sort(models.begin(), models.end());
  std::string list;
  for (const std::string& model : models) list += (list.empty() ? "" : ", ") + model;
  return list.empty() ? "none found" : list;
}

bool is_model_name(const std::string& model) {
  return !model.empty() && std::all_of(model.begin(), model.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '_' || c == '-';
  });
}

}  // namespace

namespace detail {

void check_size(const RobotModel& robot, const JointVector& q, const char* what) {
  if (q.size() != robot.dof()) {
    throw std::invalid_argument(std::string(what) + ": joint vector of size " +
                                std::to_string(q.size()) + " for robot '" + robot.name() +
                                "' with " + std::to_string(robot.dof()) + " joints");
  }
}

}  // namespace detail

RobotModel RobotModel::from_urdf_file(const std::string& path, const std::string& tool_link) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  if (!file || !std::filesystem::is_regular_file(path)) throw error_in(path, "cannot open file");
  text << file.rdbuf();
  return from_urdf_string(text.str(), path, tool_link);
}

RobotModel RobotModel::from_urdf_string(const std::string& urdf_xml, const std::string& source_name,
                                        const std::string& tool_link) {
  std::string urdfdom_error;
  const urdf::ModelInterfaceSharedPtr model = parse_capturing_errors(urdf_xml, urdfdom_error);
  if (!model) throw error_in(source_name, diagnose_invalid_urdf(urdf_xml, urdfdom_error));

  auto impl = std::make_shared<Impl>();
  impl->name = model->getName();
  impl->base_link = model->getRoot()->name;
  impl->tool_link = tool_link;
  for (const urdf::JointConstSharedPtr& joint : joints_to(*model, tool_link, source_name)) {
    add_joint(*joint, source_name, *impl);
  }
  if (impl->joint_names.empty()) {
    throw error_in(source_name,
                   "no moving joint between '" + impl->base_link + "' and '" + tool_link + "'");
  }
  compute_reach(*impl);
  return RobotModel(std::move(impl));
}

const std::string& RobotModel::name() const { return impl_->name; }
const std::string& RobotModel::base_link() const { return impl_->base_link; }
const std::string& RobotModel::tool_link() const { return impl_->tool_link; }
int RobotModel::dof() const { return static_cast<int>(impl_->joint_names.size()); }
const std::vector<std::string>& RobotModel::joint_names() const { return impl_->joint_names; }
const std::vector<JointLimits>& RobotModel::limits() const { return impl_->limits; }
double RobotModel::reach_bound() const { return impl_->reach_bound; }
geometry::Vec3 RobotModel::p_B_first_joint() const { return impl_->p_B_first_joint; }

JointVector RobotModel::home() const {
  JointVector q(dof());
  for (int i = 0; i < dof(); ++i) {
    const JointLimits& limits = impl_->limits[static_cast<std::size_t>(i)];
    q(i) = (limits.lower + limits.upper) / 2;
  }
  return q;
}

bool RobotModel::within_limits(const JointVector& q, double tolerance) const {
  detail::check_size(*this, q, "within_limits");
  for (int i = 0; i < dof(); ++i) {
    const JointLimits& limits = impl_->limits[static_cast<std::size_t>(i)];
    if (!(q(i) >= limits.lower - tolerance && q(i) <= limits.upper + tolerance)) return false;
  }
  return true;
}

std::filesystem::path robot_file(const std::string& model) {
  try {
    if (!is_model_name(model)) throw std::runtime_error("not a model name");
    return common::data_file(std::string(kRobotsDirectory) + "/" + model + kUrdfExtension);
  } catch (const std::runtime_error&) {
    throw RobotModelError("unknown robot model '" + model + "' (bundled: " + bundled_models() +
                          ")");
  }
}

RobotModel load_robot(const std::string& model) {
  return RobotModel::from_urdf_file(robot_file(model).string());
}

JointVector random_configuration(const RobotModel& robot, std::mt19937_64& random) {
  JointVector q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const JointLimits& limits = robot.limits()[static_cast<std::size_t>(i)];
    q(i) = std::uniform_real_distribution<double>(limits.lower, limits.upper)(random);
  }
  return q;
}

geometry::Pose forward_kinematics(const RobotModel& robot, const JointVector& q) {
  detail::check_size(robot, q, "forward_kinematics");
  KDL::ChainFkSolverPos_recursive solver(robot.impl().chain);
  KDL::Frame X_BT;
  solver.JntToCart(detail::to_kdl(q), X_BT);
  return detail::to_pose(X_BT);
}

Jacobian jacobian(const RobotModel& robot, const JointVector& q) {
  detail::check_size(robot, q, "jacobian");
  // KDL's Jacobian: the end frame's twist (linear velocity of its origin, then angular
  // velocity) per unit joint rate, expressed in the base: exactly our convention.
  KDL::ChainJntToJacSolver solver(robot.impl().chain);
  KDL::Jacobian J(static_cast<unsigned int>(robot.dof()));
  solver.JntToJac(detail::to_kdl(q), J);
  return J.data;
}

}  // namespace tabula::kinematics

#include "tabula/scene/scene_io.hpp"

#include "tabula/common/input_file.hpp"
#include "tabula/common/text.hpp"
#include "tabula/common/utf8.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "tabula/geometry/spatial_grid.hpp"

namespace tabula::scene {
namespace {

// ordered_json keeps the file's key order, so the first problem reported is the first in the file.
using Json = nlohmann::ordered_json;
using geometry::Vec2;
using geometry::Vec3;

enum class Bound { Positive, NonNegative };

/// A closed range of a number and its unit, for messages ("1e-12 is out of range [0.0001, 10] m").
struct Range {
  double lo;
  double hi;
  const char* unit;
};

constexpr const char* kMetres = "m";
constexpr Range kObjectDimensionRange{kMinLength, kMaxObjectDimension, kMetres};
constexpr Range kRadiusRange{kMinLength, kMaxObjectDimension / 2, kMetres};
constexpr Range kVertexRange{-kMaxObjectDimension, kMaxObjectDimension, kMetres};
constexpr Range kCoordinateRange{-kMaxCoordinate, kMaxCoordinate, kMetres};
constexpr Range kAngleRange{-kMaxAngle, kMaxAngle, "rad"};
/// A camera image: beyond 8192 pixels a side is a typing mistake (and a huge render).
constexpr Range kImageSizeRange{1, 8192, "px"};
/// Focal lengths in pixels: a Kinect has 525-580; 1 to 1e5 covers every real lens.
constexpr Range kFocalRange{1, 1e5, "px"};
constexpr Range kTableSideRange{kMinTableSide, kMaxTableSide, kMetres};
constexpr Range kGripperRange{kMinLength, kMaxGripperDimension, kMetres};
constexpr Range kGripperMarginRange{0, kMaxGripperDimension, kMetres};
constexpr Range kDistanceRange{0, kMaxPlanningDistance, kMetres};
constexpr Range kPositiveDistanceRange{kMinLength, kMaxPlanningDistance, kMetres};
constexpr Range kContactToleranceRange{0, kMaxContactTolerance, kMetres};
constexpr Range kPushRange{kMinLength, kMaxPushLength, kMetres};
constexpr Range kCostGainRange{kMinCostGain, kMaxCostGain, "1/m"};

template <typename Parameters>
struct NumberField {
  const char* name;
  double Parameters::*member;
  Bound bound;
  Range range;
};

constexpr NumberField<GripperParameters> kGripperFields[] = {
    {"opening", &GripperParameters::opening, Bound::Positive, kGripperRange},
    {"closed_opening", &GripperParameters::closed_opening, Bound::Positive, kGripperRange},
    {"finger_width", &GripperParameters::finger_width, Bound::Positive, kGripperRange},
    {"finger_depth", &GripperParameters::finger_depth, Bound::Positive, kGripperRange},
    {"finger_length", &GripperParameters::finger_length, Bound::Positive, kGripperRange},
    {"palm_height", &GripperParameters::palm_height, Bound::Positive, kGripperRange},
    {"width_margin", &GripperParameters::width_margin, Bound::NonNegative, kGripperMarginRange},
};

constexpr NumberField<PlanningParameters> kPlanningFields[] = {
    {"contact_tolerance", &PlanningParameters::contact_tolerance, Bound::NonNegative,
     kContactToleranceRange},
    {"grasp_clearance", &PlanningParameters::grasp_clearance, Bound::NonNegative, kDistanceRange},
    {"grasp_depth", &PlanningParameters::grasp_depth, Bound::Positive, kPositiveDistanceRange},
    {"push_backoff", &PlanningParameters::push_backoff, Bound::NonNegative, kDistanceRange},
    {"push_gap", &PlanningParameters::push_gap, Bound::NonNegative, kDistanceRange},
    {"push_tip_clearance", &PlanningParameters::push_tip_clearance, Bound::NonNegative,
     kDistanceRange},
    {"push_below_top", &PlanningParameters::push_below_top, Bound::NonNegative, kDistanceRange},
    {"min_push", &PlanningParameters::min_push, Bound::Positive, kPushRange},
    {"max_push", &PlanningParameters::max_push, Bound::Positive, kPushRange},
    {"cost_gain", &PlanningParameters::cost_gain, Bound::Positive, kCostGainRange},
    {"safe_distance", &PlanningParameters::safe_distance, Bound::NonNegative, kDistanceRange},
};
constexpr const char* kFixedLengthPush = "fixed_length_push";
constexpr const char* kPreset = "preset";

constexpr const char* kBoxFields[] = {"size"};
constexpr const char* kCylinderFields[] = {"radius", "height"};
constexpr const char* kConvexFields[] = {"vertices"};
constexpr int kMinConvexVertices = 4;

template <typename Range>
bool contains(const Range& names, const std::string& key) {
  return std::any_of(std::begin(names), std::end(names),
                     [&](const char* name) { return key == name; });
}

std::string json_quoted(const std::string& s) { return Json(s).dump(); }

/// Tokens from the file are cut to this many characters in messages ("…" follows).
constexpr std::size_t kMaxTokenCharacters = common::kMaxQuotedBytes;

/// Text from the file fit for a one-line message: at most max_characters characters then "…",
/// control characters and bytes that are not UTF-8 written as \xNN.
std::string printable(std::string_view s, std::size_t max_characters = kMaxTokenCharacters) {
  std::string out;
  std::size_t characters = 0;
  bool cut = false;
  common::for_each_code_point(s, [&](char32_t code_point, std::string_view bytes) {
    if (cut) return;
    if (characters == max_characters) {
      cut = true;
      return;
    }
    ++characters;
    if (code_point == common::kInvalidCodePoint || code_point < 0x20 || code_point == 0x7F) {
      char escaped[8];  // an invalid byte or a control character: one byte
      std::snprintf(escaped, sizeof escaped, "\\x%02X",
                    static_cast<unsigned>(static_cast<unsigned char>(bytes[0])));
      out += escaped;
    } else {
      out.append(bytes);
    }
  });
  return cut ? out + "…" : out;
}

/// A message that quotes the file (nlohmann's): whole, but printable.
std::string printable_message(std::string_view s) {
  return printable(s, std::numeric_limits<std::size_t>::max());
}

/// A string from the file (an id, a key) as a JSON string for a message, cut to
/// kMaxTokenCharacters characters then "…" (bytes that are not UTF-8 become U+FFFD).
std::string quoted_token(const std::string& s) {
  std::size_t characters = 0;
  std::size_t end = 0;
  for (; end < s.size(); ++end) {
    const bool continuation = (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80;
    if (!continuation && characters++ == kMaxTokenCharacters) break;
  }
  const std::string cut = end < s.size() ? s.substr(0, end) + "…" : s;
  return Json(cut).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string index_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}
std::string member_path(const std::string& path, const std::string& key) {
  const std::string shown = printable(key);
  return path.empty() ? shown : path + "." + shown;
}

/// A number as %g writes it ("0.0001", "1e-12", "1e+308"): never hundreds of digits.
using common::readable;

std::string range_text(const Range& range) {
  return "[" + readable(range.lo) + ", " + readable(range.hi) + "] " + range.unit;
}

/// Reads the JSON tree into a Scene, failing with "FILE: PATH: problem" at the first problem.
class SceneReader {
 public:
  explicit SceneReader(std::string file) : file_(std::move(file)) {}

  Scene read(const Json& root) const {
    if (!root.is_object()) fail_at_root("expected a JSON object");
    read_format(root);
    Scene scene;
    for (const auto& [key, value] : root.items()) {
      if (key == "format") continue;
      if (key == "table") {
        scene.table = read_table(value, key);
      } else if (key == "objects") {
        scene.objects = read_objects(value, key);
      } else if (key == "robot") {
        scene.robot = read_robot(value, key);
      } else if (key == "camera") {
        (void)read_camera(value, key);  // validated here; parse_scene_camera returns it
      } else if (key != "gripper" && key != "planning") {
        fail(member_path("", key), "unknown field");
      }
    }
    require(root, "", {"table", "objects", "robot"});
    // The gripper's preset must be applied before its overrides, whatever the key order.
    if (root.contains("gripper")) scene.gripper = read_gripper(root.at("gripper"), "gripper");
    if (root.contains("planning")) {
      scene.planning = read_planning(root.at("planning"), "planning", scene.table);
    }
    return scene;
  }

  SceneCamera read_camera(const Json& value, const std::string& path) const {
    expect_object(value, path);
    SceneCamera camera;
    for (const auto& [key, element] : value.items()) {
      const std::string field = member_path(path, key);
      if (key == "pose") {
        camera.X_WC = read_pose(element, field);
      } else if (key == "intrinsics") {
        camera.intrinsics = read_intrinsics(element, field);
      } else {
        fail(field, "unknown field");
      }
    }
    return camera;
  }

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw SceneError(file_ + ": " + path + ": " + problem);
  }
  [[noreturn]] void fail_at_root(const std::string& problem) const {
    throw SceneError(file_ + ": " + problem);
  }

 private:
  void read_format(const Json& root) const {
    if (!root.contains("format")) fail("format", "missing");
    const Json& format = root.at("format");
    if (!format.is_string() || format.get<std::string>() != kSceneFormat) {
      fail("format", "expected " + json_quoted(kSceneFormat));
    }
  }

  void require(const Json& object, const std::string& path,
               std::initializer_list<const char*> keys) const {
    for (const char* key : keys) {
      if (!object.contains(key)) fail(member_path(path, key), "missing");
    }
  }

  void expect_object(const Json& value, const std::string& path) const {
    if (!value.is_object()) fail(path, "expected an object");
  }

  static bool is_finite_number(const Json& value) {
    return value.is_number() && std::isfinite(value.get<double>());
  }

  double read_number(const Json& value, const std::string& path, Bound bound,
                     const Range& range) const {
    const bool ok = is_finite_number(value) &&
                    (bound == Bound::Positive ? value.get<double>() > 0 : value.get<double>() >= 0);
    if (!ok) {
      fail(path, bound == Bound::Positive ? "expected a positive number"
                                          : "expected a non-negative number");
    }
    check_range(value.get<double>(), path, range);
    return value.get<double>();
  }

  void check_range(double x, const std::string& path, const Range& range) const {
    if (!(x >= range.lo && x <= range.hi)) {
      fail(path, readable(x) + " is out of range " + range_text(range));
    }
  }

  template <typename Vector>
  void check_ranges(const Vector& v, const std::string& path, const Range& range) const {
    for (Eigen::Index i = 0; i < v.size(); ++i) check_range(v[i], path, range);
  }

  /// An array of exactly n finite numbers (all > 0 when positive).
  std::vector<double> read_numbers(const Json& value, const std::string& path, std::size_t n,
                                   bool positive) const {
    const std::string problem =
        "expected " + std::to_string(n) + (positive ? " positive numbers" : " numbers");
    if (!value.is_array() || value.size() != n) fail(path, problem);
    std::vector<double> numbers;
    for (const Json& element : value) {
      if (!is_finite_number(element) || (positive && element.get<double>() <= 0)) {
        fail(path, problem);
      }
      numbers.push_back(element.get<double>());
    }
    return numbers;
  }

  Vec3 read_vec3(const Json& value, const std::string& path, bool positive) const {
    const std::vector<double> n = read_numbers(value, path, 3, positive);
    return {n[0], n[1], n[2]};
  }

  std::string read_id_string(const Json& value, const std::string& path) const {
    // (ids are valid UTF-8: the JSON parser rejects anything else with a line and column)
    if (!value.is_string() || value.get<std::string>().empty()) {
      fail(path, "expected a non-empty string");
    }
    return value.get<std::string>();
  }

  geometry::Pose read_pose(const Json& value, const std::string& path) const {
    expect_object(value, path);
    for (const auto& [key, element] : value.items()) {
      if (key != "xyz" && key != "rpy") fail(member_path(path, key), "unknown field");
    }
    require(value, path, {"xyz", "rpy"});
    const Vec3 xyz = read_vec3(value.at("xyz"), path + ".xyz", false);
    check_ranges(xyz, path + ".xyz", kCoordinateRange);
    const Vec3 rpy = read_vec3(value.at("rpy"), path + ".rpy", false);
    check_ranges(rpy, path + ".rpy", kAngleRange);
    return geometry::pose_from_xyz_rpy(xyz, rpy);
  }

  CameraIntrinsics read_intrinsics(const Json& value, const std::string& path) const {
    expect_object(value, path);
    CameraIntrinsics k;
    auto image_size = [&](const Json& v, const std::string& field) {
      if (!v.is_number_integer() && !v.is_number_unsigned()) fail(field, "expected an integer");
      const double x = v.get<double>();
      check_range(x, field, kImageSizeRange);
      return static_cast<int>(x);
    };
    for (const auto& [key, element] : value.items()) {
      const std::string field = member_path(path, key);
      if (key == "width") {
        k.width = image_size(element, field);
      } else if (key == "height") {
        k.height = image_size(element, field);
      } else if (key != "fx" && key != "fy" && key != "cx" && key != "cy") {
        fail(field, "unknown field");
      }
    }
    // The principal point's range depends on the size, whatever the key order.
    for (const auto& [key, element] : value.items()) {
      const std::string field = member_path(path, key);
      if (key == "fx") k.fx = read_number(element, field, Bound::Positive, kFocalRange);
      if (key == "fy") k.fy = read_number(element, field, Bound::Positive, kFocalRange);
      if (key == "cx") {
        k.cx = read_number(element, field, Bound::NonNegative, {0, double(k.width), "px"});
      }
      if (key == "cy") {
        k.cy = read_number(element, field, Bound::NonNegative, {0, double(k.height), "px"});
      }
    }
    return k;
  }

  Table read_table(const Json& value, const std::string& path) const {
    expect_object(value, path);
    Table table;
    for (const auto& [key, element] : value.items()) {
      const std::string field = member_path(path, key);
      if (key == "pose") {
        table.X_WT = read_pose(element, field);
        // The table top is a horizontal plane: its frame's z must be the world's z.
        const Vec3 rpy = read_vec3(element.at("rpy"), field + ".rpy", false);
        if (rpy.x() != 0 || rpy.y() != 0) fail(field + ".rpy", "expected roll and pitch 0");
      } else if (key == "size") {
        const std::vector<double> size = read_numbers(element, field, 2, true);
        table.size = Vec2(size[0], size[1]);
        check_ranges(table.size, field, kTableSideRange);
      } else {
        fail(field, "unknown field");
      }
    }
    require(value, path, {"pose", "size"});
    return table;
  }

  std::vector<SceneObject> read_objects(const Json& value, const std::string& path) const {
    if (!value.is_array()) fail(path, "expected an array");
    std::vector<SceneObject> objects;
    objects.reserve(value.size());
    std::unordered_set<std::string> ids;
    ids.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string object_path = index_path(path, i);
      SceneObject object = read_object(value[i], object_path);
      if (!ids.insert(object.id).second) {
        fail(object_path + ".id", "duplicate id " + quoted_token(object.id));
      }
      objects.push_back(std::move(object));
    }
    return objects;
  }

  SceneObject read_object(const Json& value, const std::string& path) const {
    expect_object(value, path);
    require(value, path, {"id"});
    SceneObject object;
    object.id = read_id_string(value.at("id"), path + ".id");
    require(value, path, {"shape"});
    const Json& shape = value.at("shape");
    const std::string shape_name = shape.is_string() ? shape.get<std::string>() : "";
    if (shape_name == "box") {
      object.shape.kind = ShapeKind::Box;
    } else if (shape_name == "cylinder") {
      object.shape.kind = ShapeKind::Cylinder;
    } else if (shape_name == "convex") {
      object.shape.kind = ShapeKind::Convex;
    } else {
      fail(path + ".shape", R"(expected "box", "cylinder" or "convex")");
    }
    for (const auto& [key, element] : value.items()) {
      const std::string field = member_path(path, key);
      if (key == "id" || key == "shape") continue;
      if (key == "pose") {
        object.X_WO = read_pose(element, field);
      } else if (key == "size" && shape_name == "box") {
        object.shape.size = read_vec3(element, field, true);
        check_ranges(object.shape.size, field, kObjectDimensionRange);
      } else if (key == "radius" && shape_name == "cylinder") {
        object.shape.radius = read_number(element, field, Bound::Positive, kRadiusRange);
      } else if (key == "height" && shape_name == "cylinder") {
        object.shape.height = read_number(element, field, Bound::Positive, kObjectDimensionRange);
      } else if (key == "vertices" && shape_name == "convex") {
        object.shape.vertices_O = read_vertices(element, field);
      } else if (contains(kBoxFields, key) || contains(kCylinderFields, key) ||
                 contains(kConvexFields, key)) {
        fail(field, "not a field of a " + quoted_token(shape_name));
      } else {
        fail(field, "unknown field");
      }
    }
    if (shape_name == "box") {
      for (const char* key : kBoxFields) require(value, path, {key});
    } else if (shape_name == "cylinder") {
      for (const char* key : kCylinderFields) require(value, path, {key});
    } else {
      for (const char* key : kConvexFields) require(value, path, {key});
    }
    require(value, path, {"pose"});
    return object;
  }

  std::vector<Vec3> read_vertices(const Json& value, const std::string& path) const {
    const std::string problem =
        "expected an array of at least " + std::to_string(kMinConvexVertices) + " points";
    if (!value.is_array() || value.size() < static_cast<std::size_t>(kMinConvexVertices)) {
      fail(path, problem);
    }
    std::vector<Vec3> vertices;
    for (std::size_t i = 0; i < value.size(); ++i) {
      vertices.push_back(read_vec3(value[i], index_path(path, i), false));
      check_ranges(vertices.back(), index_path(path, i), kVertexRange);
    }
    geometry::ConvexSolid hull;
    try {
      hull = geometry::ConvexSolid::hull_of(vertices);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception&) {  // degenerate, or a numerical failure of the hull
      fail(path, "the points do not span a solid (all coplanar)");
    }
    const double thickness = thinnest_width(hull);
    if (thickness < kObjectDimensionRange.lo) {
      fail(path, "the solid is " + readable(thickness) + " m thin, out of range " +
                     range_text(kObjectDimensionRange));
    }
    return vertices;
  }

  RobotPlacement read_robot(const Json& value, const std::string& path) const {
    expect_object(value, path);
    RobotPlacement robot;
    for (const auto& [key, element] : value.items()) {
      const std::string field = member_path(path, key);
      if (key == "model") {
        robot.model = read_id_string(element, field);
      } else if (key == "base") {
        robot.X_WB = read_pose(element, field);
      } else {
        fail(field, "unknown field");
      }
    }
    require(value, path, {"model", "base"});
    return robot;
  }

  /// The least width of a convex solid across its faces' planes (how thin it is).
  static double thinnest_width(const geometry::ConvexSolid& solid) {
    const std::vector<Vec3>& vertices = solid.vertices();
    double thinnest = std::numeric_limits<double>::infinity();
    for (const auto& triangle : solid.triangles()) {
      const Vec3& a = vertices[static_cast<std::size_t>(triangle[0])];
      const Vec3 normal = (vertices[static_cast<std::size_t>(triangle[1])] - a)
                              .cross(vertices[static_cast<std::size_t>(triangle[2])] - a);
      if (!(normal.norm() > 0)) continue;
      const Vec3 unit = normal.normalized();
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (const Vec3& p : vertices) {
        lo = std::min(lo, unit.dot(p));
        hi = std::max(hi, unit.dot(p));
      }
      thinnest = std::min(thinnest, hi - lo);
    }
    return thinnest;
  }

  GripperParameters read_gripper(const Json& value, const std::string& path) const {
    expect_object(value, path);
    GripperParameters gripper;
    if (value.contains(kPreset)) {
      const Json& preset = value.at(kPreset);
      const std::string field = member_path(path, kPreset);
      if (!preset.is_string()) fail(field, "expected a string");
      try {
        gripper = gripper_preset(preset.get<std::string>());
      } catch (const std::invalid_argument& error) {
        fail(field, error.what());
      }
    }
    for (const auto& [key, element] : value.items()) {
      if (key == kPreset) continue;
      const auto* field = std::find_if(std::begin(kGripperFields), std::end(kGripperFields),
                                       [&key = key](const auto& f) { return key == f.name; });
      if (field == std::end(kGripperFields)) fail(member_path(path, key), "unknown parameter");
      gripper.*(field->member) =
          read_number(element, member_path(path, key), field->bound, field->range);
    }
    if (gripper.closed_opening >= gripper.opening) {
      fail(member_path(path, "closed_opening"), "expected less than the opening");
    }
    if (2 * gripper.width_margin >= gripper.opening) {
      fail(member_path(path, "width_margin"), "expected less than half the opening");
    }
    return gripper;
  }

  PlanningParameters read_planning(const Json& value, const std::string& path,
                                   const Table& table) const {
    expect_object(value, path);
    PlanningParameters planning;
    for (const auto& [key, element] : value.items()) {
      const std::string field_path = member_path(path, key);
      if (key == kFixedLengthPush) {
        if (!element.is_boolean()) fail(field_path, "expected true or false");
        planning.fixed_length_push = element.get<bool>();
        continue;
      }
      const auto* field = std::find_if(std::begin(kPlanningFields), std::end(kPlanningFields),
                                       [&key = key](const auto& f) { return key == f.name; });
      if (field == std::end(kPlanningFields)) fail(field_path, "unknown parameter");
      planning.*(field->member) = read_number(element, field_path, field->bound, field->range);
    }
    if (planning.min_push > planning.max_push) {
      fail(member_path(path, "max_push"), "expected at least min_push");
    }
    // A push the file asks for that is longer than the table's diagonal cannot keep the object
    // on the table (the default, 0.6 m, is not held against small tables).
    const double diagonal = table.size.norm();
    if (value.contains("max_push") && planning.max_push > diagonal) {
      fail(member_path(path, "max_push"), readable(planning.max_push) +
                                              " m is longer than the table's diagonal (" +
                                              readable(diagonal) + " m)");
    }
    const double exponent = planning.cost_gain * planning.safe_distance;
    if (exponent > kMaxCostExponent) {
      fail(member_path(path, "cost_gain"),
           "cost_gain × safe_distance = " + readable(exponent) + " is out of range [0, " +
               readable(kMaxCostExponent) + "] (the dearest push would cost e^" +
               readable(exponent) + ")");
    }
    return planning;
  }

  std::string file_;
};

/// "line L, column C" of the character at a parse error's byte count (nlohmann counts the
/// characters read, the offending one included).
std::string line_and_column(std::string_view text, std::size_t bytes_read) {
  const std::size_t offset = std::min(bytes_read > 0 ? bytes_read - 1 : 0, text.size());
  const std::string_view before = text.substr(0, offset);
  const auto line = 1 + std::count(before.begin(), before.end(), '\n');
  const std::size_t last_newline = before.rfind('\n');
  const std::size_t column =
      last_newline == std::string_view::npos ? offset + 1 : offset - last_newline;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// nlohmann's message without its "[json.exception...] parse error at line L, column C: " prefix,
/// and with the token it quotes ("last read: '…'") made printable (it can be megabytes long,
/// and hold the bytes that are not UTF-8).
std::string parse_problem(const std::string& what) {
  const std::size_t column = what.find("column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  const std::string problem = colon == std::string::npos ? what : what.substr(colon + 2);
  constexpr std::string_view kLastRead = "last read: '";
  const std::size_t token = problem.find(kLastRead);
  if (token == std::string::npos || problem.back() != '\'') return printable_message(problem);
  const std::size_t start = token + kLastRead.size();
  return printable_message(problem.substr(0, start)) +
         printable(std::string_view(problem).substr(start, problem.size() - 1 - start)) + "'";
}

/// Objects of the format have at most a dozen fields; more means unknown ones. Past this many,
/// parsing stops (ordered_json finds a key by a linear search, so a file with 10^5 keys in one
/// object would take quadratic time to parse).
constexpr std::size_t kMaxFieldsPerObject = 64;
/// The format nests 5 deep (root, objects, an object, its pose, xyz); past this depth, parsing
/// stops (a file of a million '[' would otherwise build a million nested arrays).
constexpr std::size_t kMaxNesting = 32;
/// Up to this many keys an object's duplicate check is a linear search, then a hash set.
constexpr std::size_t kLinearKeySearch = 16;

/// A problem KeyChecker found.
struct KeyProblem {
  std::string path;
  std::string problem;
};

/// A SAX pass over the text before the tree is built: it follows the parser's position, to
/// reject duplicate keys (nlohmann's tree keeps the last one silently) and objects with too many
/// fields, naming the path. (Not a parser callback: nlohmann's callback parser scans the parent
/// array after every element, quadratic in the number of objects.) It stops at a syntax error,
/// which the tree's parse then reports with its position.
class KeyChecker final : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return element_done(); }
  bool boolean(bool /*value*/) override { return element_done(); }
  bool number_integer(number_integer_t /*value*/) override { return element_done(); }
  bool number_unsigned(number_unsigned_t /*value*/) override { return element_done(); }
  bool number_float(number_float_t /*value*/, const string_t& /*text*/) override {
    return element_done();
  }
  bool string(string_t& /*value*/) override { return element_done(); }
  bool binary(binary_t& /*value*/) override { return element_done(); }
  bool start_object(std::size_t /*elements*/) override { return open(false); }
  bool key(string_t& key) override { return add_key(key); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t /*elements*/) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& /*error*/) override {
    return false;
  }

  /// The first problem found, if any.
  const std::optional<KeyProblem>& problem() const { return problem_; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;              ///< array: the current element's
    std::string key;                    ///< object: the current member's
    std::size_t fields = 0;             ///< object: keys so far
    std::vector<std::string> keys;      ///< object: the keys while few
    std::unordered_set<std::string> key_set;  ///< object: the keys once there are more
  };

  /// False (stop) when nested too deep.
  bool open(bool array) {
    if (depth_ == kMaxNesting) {
      problem_ = KeyProblem{path_of(depth_ + 1),
                            "nested deeper than " + std::to_string(kMaxNesting) + " levels"};
      return false;
    }
    if (depth_ == frames_.size()) frames_.emplace_back();
    Frame& frame = frames_[depth_++];
    frame.array = array;
    frame.index = 0;
    frame.key.clear();
    frame.fields = 0;
    frame.keys.clear();
    frame.key_set.clear();
    return true;
  }

  bool close() {
    --depth_;
    return element_done();
  }

  bool element_done() {
    if (depth_ > 0 && frames_[depth_ - 1].array) ++frames_[depth_ - 1].index;
    return true;
  }

  /// False (stop) at a duplicate key or one too many.
  bool add_key(const std::string& key) {
    Frame& frame = frames_[depth_ - 1];
    bool duplicate = false;
    if (frame.key_set.empty()) {
      duplicate = std::find(frame.keys.begin(), frame.keys.end(), key) != frame.keys.end();
      frame.keys.push_back(key);
      if (frame.keys.size() > kLinearKeySearch) {
        frame.key_set.insert(frame.keys.begin(), frame.keys.end());
      }
    } else {
      duplicate = !frame.key_set.insert(key).second;
    }
    if (duplicate) {
      problem_ = KeyProblem{path(), "duplicate key " + quoted_token(key)};
      return false;
    }
    if (++frame.fields > kMaxFieldsPerObject) {
      problem_ = KeyProblem{path(), "more than " + std::to_string(kMaxFieldsPerObject) + " fields"};
      return false;
    }
    frame.key = key;
    return true;
  }

  /// The path of the innermost open object or array ("objects[1].pose"; "" at the root).
  std::string path() const { return path_of(depth_); }

  /// The path of the open object or array at this depth (1: the root).
  std::string path_of(std::size_t depth) const {
    std::string path;
    for (std::size_t i = 0; i + 1 < depth; ++i) {
      path = frames_[i].array ? index_path(path, frames_[i].index)
                              : member_path(path, frames_[i].key);
    }
    return path;
  }

  std::vector<Frame> frames_;  ///< frames_[0, depth_) are open; the rest are kept for reuse
  std::size_t depth_ = 0;
  std::optional<KeyProblem> problem_;
};

Json parse_json(std::string_view text, const std::string& file) {
  try {
    KeyChecker checker;
    (void)Json::sax_parse(text, &checker);
    if (const auto& problem = checker.problem()) {
      throw SceneError(file + ": " + (problem->path.empty() ? "" : problem->path + ": ") +
                       problem->problem);
    }
    return Json::parse(text);  // (a syntax error stopped the check: this reports it)
  } catch (const Json::parse_error& error) {
    throw SceneError(file + ": " + line_and_column(text, error.byte) + ": invalid JSON (" +
                     parse_problem(error.what()) + ")");
  } catch (const Json::exception& error) {  // e.g. a number too large for a double
    const std::string what = error.what();
    const std::size_t bracket = what.find("] ");
    const std::string problem = bracket == std::string::npos ? what : what.substr(bracket + 2);
    throw SceneError(file + ": invalid JSON (" + printable_message(problem) + ")");
  }
}

// ---- physical validation --------------------------------------------------------------------

/// Below this, a vertical offset is rounding noise: it is neither snapped nor noted.
constexpr double kNegligibleOffset = 1e-9;
/// Footprints overlap when their intersection is larger than this (m², far above rounding).
constexpr double kMinOverlapArea = 1e-9;
constexpr double kMillimetresPerMetre = 1000.0;

/// Metres as millimetres with one decimal, as in notes and errors ("0.8").
std::string millimetres(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", metres * kMillimetresPerMetre);
  return buffer;
}

/// A snap's amount for a note: "0.8", or "<0.1" for what would print as 0.0.
std::string snap_amount(double metres) {
  const std::string amount = millimetres(metres);
  return amount == "0.0" ? "<0.1" : amount;
}

struct Body {
  geometry::ConvexSolid solid;
  std::vector<Vec2> footprint;
  geometry::Rect2 footprint_bounds;  ///< x-y bounds of the footprint (unchanged by snapping)
  double bottom = 0;
  double top = 0;
};

/// A grid holding every body's footprint bounds: the bodies whose footprints may overlap one's
/// are found without looking at all of them (loading stays O(n log n) for n objects).
geometry::SpatialGrid footprint_grid(const std::vector<Body>& bodies) {
  std::vector<geometry::Rect2> rects;
  rects.reserve(bodies.size());
  for (const Body& body : bodies) rects.push_back(body.footprint_bounds);
  return geometry::SpatialGrid(rects);
}

/// Area centroid of a convex polygon (the vertex mean when it has no area).
Vec2 polygon_centroid(const std::vector<Vec2>& polygon) {
  Vec2 sum = Vec2::Zero();
  double twice_area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    twice_area += cross;
    sum += cross * (a + b);
  }
  if (std::abs(twice_area) <= kMinOverlapArea) {
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : polygon) mean += p;
    return polygon.empty() ? mean : Vec2(mean / static_cast<double>(polygon.size()));
  }
  return sum / (3 * twice_area);
}

std::string object_label(const Scene& scene, std::size_t i) {
  return index_path("objects", i) + " (" + quoted_token(scene.objects[i].id) + ")";
}

bool footprints_overlap(const Body& a, const Body& b) {
  return geometry::convex_intersection_area(a.footprint, b.footprint) > kMinOverlapArea;
}

void check_on_table(const Scene& scene, const std::vector<Body>& bodies,
                    const SceneReader& reader) {
  const geometry::Pose X_TW = scene.table.X_WT.inverse();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Vec2 c_W = polygon_centroid(bodies[i].footprint);
    const Vec3 p_T = X_TW * Vec3(c_W.x(), c_W.y(), scene.table.top_z());
    if (std::abs(p_T.x()) > scene.table.size.x() / 2 ||
        std::abs(p_T.y()) > scene.table.size.y() / 2) {
      reader.fail(object_label(scene, i), "off the table");
    }
  }
}

/// Finds each object's support, lowest object first, and snaps it onto it (see the header).
void snap_onto_supports(Scene& scene, std::vector<Body>& bodies,
                        const geometry::SpatialGrid& grid, const SceneReader& reader) {
  const double tolerance = scene.planning.contact_tolerance;
  const double table_top = scene.table.top_z();
  std::vector<std::size_t> order(bodies.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return bodies[a].bottom < bodies[b].bottom;
  });
  constexpr std::size_t kNotSettled = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> settled_rank(bodies.size(), kNotSettled);  // place in settling order
  std::size_t settled_count = 0;
  std::vector<std::string> notes(bodies.size());  // in the objects' order
  for (const std::size_t i : order) {
    Body& body = bodies[i];
    double support_top = table_top;
    std::string support_name = "the table";
    if (std::abs(body.bottom - table_top) > tolerance) {
      // The settled objects whose footprint bounds meet this one's (the others' footprints
      // cannot overlap it), in settling order, as if all settled ones were searched.
      std::vector<std::size_t> settled;
      for (const int j : grid.query(body.footprint_bounds)) {
        if (settled_rank[static_cast<std::size_t>(j)] != kNotSettled) {
          settled.push_back(static_cast<std::size_t>(j));
        }
      }
      std::sort(settled.begin(), settled.end(),
                [&](std::size_t a, std::size_t b) { return settled_rank[a] < settled_rank[b]; });
      // Objects below whose top face meets this bottom: the highest one carries it.
      std::optional<std::size_t> supporter;
      for (const std::size_t j : settled) {
        if (std::abs(bodies[j].top - body.bottom) <= tolerance &&
            footprints_overlap(body, bodies[j]) &&
            (!supporter || bodies[j].top > bodies[*supporter].top)) {
          supporter = j;
        }
      }
      if (!supporter) {
        const std::string label = object_label(scene, i);
        if (body.bottom < table_top) {
          reader.fail(label,
                      "sinks " + millimetres(table_top - body.bottom) + " mm into the table");
        }
        std::optional<std::size_t> sunk_into;
        double below = table_top;
        for (const std::size_t j : settled) {
          if (!footprints_overlap(body, bodies[j])) continue;
          if (bodies[j].top <= body.bottom) {
            below = std::max(below, bodies[j].top);
          } else if (!sunk_into || bodies[j].top > bodies[*sunk_into].top) {
            sunk_into = j;
          }
        }
        if (sunk_into) {
          reader.fail(label, "sinks " + millimetres(bodies[*sunk_into].top - body.bottom) +
                                 " mm into " + object_label(scene, *sunk_into));
        }
        reader.fail(label, "floats " + millimetres(body.bottom - below) + " mm above its support");
      }
      support_top = bodies[*supporter].top;
      support_name = scene.objects[*supporter].id;
    }
    const double lift = support_top - body.bottom;
    if (std::abs(lift) > kNegligibleOffset) {
      scene.objects[i].X_WO.translation().z() += lift;
      body.solid = body.solid.translated(Vec3(0, 0, lift));
      body.bottom += lift;
      body.top += lift;
      notes[i] = scene.objects[i].id + ": snapped " + snap_amount(std::abs(lift)) +
                 (lift > 0 ? " mm up onto " : " mm down onto ") + support_name;
    }
    settled_rank[i] = settled_count++;
  }
  for (std::string& note : notes) {
    if (!note.empty()) scene.notes.push_back(std::move(note));
  }
}

/// Axis-aligned bounds of a body in world (x, y from the footprint).
struct Bounds {
  Vec3 min;
  Vec3 max;
};
Bounds bounds_of(const Body& body) {
  Bounds bounds{Vec3::Constant(std::numeric_limits<double>::infinity()),
                Vec3::Constant(-std::numeric_limits<double>::infinity())};
  for (const Vec2& p : body.footprint) {
    bounds.min.head<2>() = bounds.min.head<2>().cwiseMin(p);
    bounds.max.head<2>() = bounds.max.head<2>().cwiseMax(p);
  }
  bounds.min.z() = body.bottom;
  bounds.max.z() = body.top;
  return bounds;
}

void check_interpenetration(const Scene& scene, const std::vector<Body>& bodies,
                            const geometry::SpatialGrid& grid, const SceneReader& reader) {
  const double tolerance = scene.planning.contact_tolerance;
  std::vector<Bounds> bounds;
  bounds.reserve(bodies.size());
  for (const Body& body : bodies) bounds.push_back(bounds_of(body));
  // The pairs (i, j > i) in the order of all pairs, but only those whose footprint bounds meet.
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (const int neighbour : grid.query(bodies[i].footprint_bounds)) {
      const auto j = static_cast<std::size_t>(neighbour);
      if (j <= i) continue;
      // Solids whose bounds overlap by at most the tolerance along an axis cannot overlap deeper.
      const Vec3 overlap =
          bounds[i].max.cwiseMin(bounds[j].max) - bounds[i].min.cwiseMax(bounds[j].min);
      if (overlap.minCoeff() <= tolerance) continue;
      double depth = 0;
      try {
        depth = geometry::penetration_depth(bodies[i].solid, bodies[j].solid);
      } catch (const std::bad_alloc&) {
        throw;
      } catch (const std::exception& error) {
        reader.fail_at_root(object_label(scene, i) + " and " + object_label(scene, j) +
                            ": cannot compute their overlap (" + error.what() + ")");
      }
      if (depth > tolerance) {
        reader.fail_at_root(object_label(scene, i) + " and " + object_label(scene, j) +
                            " interpenetrate by " + millimetres(depth) + " mm");
      }
    }
  }
}

void settle(Scene& scene, const SceneReader& reader, const SceneLoadOptions& options) {
  std::vector<Body> bodies;
  bodies.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    Body body;
    try {  // the reader's ranges make this succeed; a geometry failure still names the object
      body.solid = solid_of(scene.objects[i]);
      body.footprint = geometry::footprint(body.solid);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& error) {
      reader.fail(object_label(scene, i),
                  std::string("cannot build its solid (") + error.what() + ")");
    }
    body.footprint_bounds = geometry::bounds_2d(body.footprint);
    body.bottom = body.solid.min_z();
    body.top = body.solid.max_z();
    bodies.push_back(std::move(body));
  }
  check_on_table(scene, bodies, reader);
  if (options.leave_to_physics) return;
  const geometry::SpatialGrid grid = footprint_grid(bodies);
  snap_onto_supports(scene, bodies, grid, reader);
  check_interpenetration(scene, bodies, grid, reader);
}

// ---- writing -------------------------------------------------------------------------------

/// Pretty-printing: objects one member per line, but an object or array that holds no object
/// and fits in kMaxInlineWidth characters on one line ({"xyz": [...], "rpy": [...]}).
constexpr std::size_t kIndent = 2;
constexpr std::size_t kMaxInlineWidth = 100;

bool holds_object(const Json& value) {
  if (value.is_object()) return true;
  if (!value.is_array()) return false;
  return std::any_of(value.begin(), value.end(), [](const Json& e) { return holds_object(e); });
}

std::string inline_json(const Json& value) {
  if (value.is_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i) text += (i ? ", " : "") + inline_json(value[i]);
    return text + "]";
  }
  if (value.is_object()) {
    std::string text = "{";
    bool first = true;
    for (const auto& [key, element] : value.items()) {
      text += (first ? "" : ", ") + json_quoted(key) + ": " + inline_json(element);
      first = false;
    }
    return text + "}";
  }
  return value.dump();  // numbers in the shortest form that reads back exactly
}

/// Appends value at the given indentation; prefix_width = characters already on the line.
void format_json(const Json& value, std::size_t indent, std::size_t prefix_width,
                 std::string* out) {
  const bool compound = value.is_object() || value.is_array();
  if (compound && !value.empty()) {
    const bool nested =
        value.is_object()
            ? std::any_of(value.begin(), value.end(), [](const Json& e) { return holds_object(e); })
            : holds_object(value);
    const std::string line = inline_json(value);
    if (nested || prefix_width + line.size() > kMaxInlineWidth) {
      const std::string inner(indent + kIndent, ' ');
      *out += value.is_object() ? "{\n" : "[\n";
      bool first = true;
      for (const auto& [key, element] : value.items()) {
        if (!first) *out += ",\n";
        first = false;
        *out += inner;
        std::size_t width = inner.size();
        if (value.is_object()) {
          *out += json_quoted(key) + ": ";
          width += json_quoted(key).size() + 2;
        }
        format_json(element, indent + kIndent, width, out);
      }
      *out += "\n" + std::string(indent, ' ') + (value.is_object() ? "}" : "]");
      return;
    }
  }
  *out += inline_json(value);
}

double clean(double x) { return x == 0 ? 0.0 : x; }  // no "-0.0" in files

Json vec_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json array = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) array.push_back(clean(v[i]));
  return array;
}

/// How many ulps around rpy_from_rotation's answer exact_rpy searches, per angle.
constexpr int kRpySearchUlps = 4;

double step_ulps(double x, int ulps) {
  const double toward =
      ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, toward);
  return x;
}

std::size_t text_length(double x) { return Json(clean(x)).dump().size(); }

/// Roll, pitch, yaw that give back exactly this rotation through pose_from_xyz_rpy, so that a
/// written scene reads back with identical poses. Rotations built from roll, pitch, yaw (every
/// parsed or generated pose) have such angles within a few ulps of rpy_from_rotation's; among
/// them, the one with the shortest text (0.1 rather than 0.09999999999999998), then the nearest.
/// Other rotations get rpy_from_rotation's angles, exact to rounding.
Vec3 exact_rpy(const Eigen::Matrix3d& R) {
  const Vec3 estimate = geometry::rpy_from_rotation(R);
  struct Candidate {
    std::size_t length;
    int distance;
    Vec3 rpy;
  };
  // Per angle: the value stepped by -kRpySearchUlps .. kRpySearchUlps ulps and its text length.
  constexpr int kSteps = 2 * kRpySearchUlps + 1;
  std::array<std::array<double, kSteps>, 3> values{};
  std::array<std::array<std::size_t, kSteps>, 3> lengths{};
  for (int axis = 0; axis < 3; ++axis) {
    for (int step = 0; step < kSteps; ++step) {
      values[axis][step] = step_ulps(estimate[axis], step - kRpySearchUlps);
      lengths[axis][step] = text_length(values[axis][step]);
    }
  }
  std::vector<Candidate> candidates;
  for (int i = 0; i < kSteps; ++i) {
    for (int j = 0; j < kSteps; ++j) {
      for (int k = 0; k < kSteps; ++k) {
        candidates.push_back({lengths[0][i] + lengths[1][j] + lengths[2][k],
                              std::abs(i - kRpySearchUlps) + std::abs(j - kRpySearchUlps) +
                                  std::abs(k - kRpySearchUlps),
                              Vec3(values[0][i], values[1][j], values[2][k])});
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     return a.length != b.length ? a.length < b.length : a.distance < b.distance;
                   });
  for (const Candidate& candidate : candidates) {
    if (geometry::pose_from_xyz_rpy(Vec3::Zero(), candidate.rpy).linear() == R)
      return candidate.rpy;
  }
  return estimate;
}

Json pose_json(const geometry::Pose& X) {
  Json pose = Json::object();
  pose["xyz"] = vec_json(X.translation());
  pose["rpy"] = vec_json(exact_rpy(X.linear()));
  return pose;
}

Json object_json(const SceneObject& object) {
  Json json = Json::object();
  json["id"] = object.id;
  switch (object.shape.kind) {
    case ShapeKind::Box:
      json["shape"] = "box";
      json["size"] = vec_json(object.shape.size);
      break;
    case ShapeKind::Cylinder:
      json["shape"] = "cylinder";
      json["radius"] = object.shape.radius;
      json["height"] = object.shape.height;
      break;
    case ShapeKind::Convex: {
      json["shape"] = "convex";
      Json vertices = Json::array();
      for (const Vec3& p_O : object.shape.vertices_O) vertices.push_back(vec_json(p_O));
      json["vertices"] = vertices;
      break;
    }
  }
  json["pose"] = pose_json(object.X_WO);
  return json;
}

/// The preset and every field that differs from it.
Json gripper_json(const GripperParameters& gripper) {
  Json json = Json::object();
  json[kPreset] = gripper.preset;
  GripperParameters base;
  try {
    base = gripper_preset(gripper.preset);
  } catch (const std::invalid_argument&) {
    json[kPreset] = base.preset;  // a hand-built scene with a made-up preset name
  }
  for (const auto& field : kGripperFields) {
    if (gripper.*(field.member) != base.*(field.member)) json[field.name] = gripper.*(field.member);
  }
  return json;
}

/// Every parameter that differs from its default.
Json planning_json(const PlanningParameters& planning) {
  const PlanningParameters defaults;
  Json json = Json::object();
  for (const auto& field : kPlanningFields) {
    if (planning.*(field.member) != defaults.*(field.member)) {
      json[field.name] = planning.*(field.member);
    }
  }
  if (planning.fixed_length_push != defaults.fixed_length_push) {
    json[kFixedLengthPush] = planning.fixed_length_push;
  }
  return json;
}

}  // namespace

Scene parse_scene(std::string_view json_text, const std::string& file) {
  return parse_scene(json_text, file, SceneLoadOptions{});
}

Scene parse_scene(std::string_view json_text, const std::string& file,
                  const SceneLoadOptions& options) {
  const Json root = parse_json(json_text, file);
  const SceneReader reader(file);
  Scene scene = reader.read(root);
  settle(scene, reader, options);
  return scene;
}

Scene read_scene_file(const std::filesystem::path& path) {
  return read_scene_file(path, SceneLoadOptions{});
}

Scene read_scene_file(const std::filesystem::path& path, const SceneLoadOptions& options) {
  std::string text;
  try {
    text = common::read_text_file(path);
  } catch (const common::FileReadError& e) {
    throw SceneError(e.what());
  }
  return parse_scene(text, path.string(), options);
}

std::optional<SceneCamera> parse_scene_camera(std::string_view json_text, const std::string& file) {
  const Json root = parse_json(json_text, file);
  if (!root.is_object() || !root.contains("camera")) return std::nullopt;
  return SceneReader(file).read_camera(root.at("camera"), "camera");
}

std::optional<SceneCamera> read_scene_camera(const std::filesystem::path& path) {
  std::string text;
  try {
    text = common::read_text_file(path);
  } catch (const common::FileReadError& e) {
    throw SceneError(e.what());
  }
  return parse_scene_camera(text, path.string());
}

std::string write_scene(const Scene& scene) {
  Json root = Json::object();
  root["format"] = kSceneFormat;
  Json table = Json::object();
  table["pose"] = pose_json(scene.table.X_WT);
  table["size"] = vec_json(scene.table.size);
  root["table"] = table;
  Json objects = Json::array();
  for (const SceneObject& object : scene.objects) objects.push_back(object_json(object));
  root["objects"] = objects;
  Json robot = Json::object();
  robot["model"] = scene.robot.model;
  robot["base"] = pose_json(scene.robot.X_WB);
  root["robot"] = robot;
  root["gripper"] = gripper_json(scene.gripper);
  Json planning = planning_json(scene.planning);
  if (!planning.empty()) root["planning"] = planning;
  std::string text;
  format_json(root, 0, 0, &text);
  return text + "\n";
}

}  // namespace tabula::scene

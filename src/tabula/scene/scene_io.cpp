#include "tabula/scene/scene_io.hpp"

#include "tabula/common/input_file.hpp"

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
#include <utility>
#include <vector>

namespace tabula::scene {
namespace {

// ordered_json keeps the file's key order, so the first problem reported is the first in the file.
using Json = nlohmann::ordered_json;
using geometry::Vec2;
using geometry::Vec3;

enum class Bound { Positive, NonNegative };

template <typename Parameters>
struct NumberField {
  const char* name;
  double Parameters::*member;
  Bound bound;
};

constexpr NumberField<GripperParameters> kGripperFields[] = {
    {"opening", &GripperParameters::opening, Bound::Positive},
    {"closed_opening", &GripperParameters::closed_opening, Bound::Positive},
    {"finger_width", &GripperParameters::finger_width, Bound::Positive},
    {"finger_depth", &GripperParameters::finger_depth, Bound::Positive},
    {"finger_length", &GripperParameters::finger_length, Bound::Positive},
    {"palm_height", &GripperParameters::palm_height, Bound::Positive},
    {"width_margin", &GripperParameters::width_margin, Bound::NonNegative},
};

constexpr NumberField<PlanningParameters> kPlanningFields[] = {
    {"contact_tolerance", &PlanningParameters::contact_tolerance, Bound::NonNegative},
    {"grasp_clearance", &PlanningParameters::grasp_clearance, Bound::NonNegative},
    {"grasp_depth", &PlanningParameters::grasp_depth, Bound::Positive},
    {"push_backoff", &PlanningParameters::push_backoff, Bound::NonNegative},
    {"push_gap", &PlanningParameters::push_gap, Bound::NonNegative},
    {"push_tip_clearance", &PlanningParameters::push_tip_clearance, Bound::NonNegative},
    {"push_below_top", &PlanningParameters::push_below_top, Bound::NonNegative},
    {"min_push", &PlanningParameters::min_push, Bound::Positive},
    {"max_push", &PlanningParameters::max_push, Bound::Positive},
    {"cost_gain", &PlanningParameters::cost_gain, Bound::Positive},
    {"safe_distance", &PlanningParameters::safe_distance, Bound::NonNegative},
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

std::string index_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}
std::string member_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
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
      } else if (key != "gripper" && key != "planning") {
        fail(key, "unknown field");
      }
    }
    require(root, "", {"table", "objects", "robot"});
    // The gripper's preset must be applied before its overrides, whatever the key order.
    if (root.contains("gripper")) scene.gripper = read_gripper(root.at("gripper"), "gripper");
    if (root.contains("planning")) scene.planning = read_planning(root.at("planning"), "planning");
    return scene;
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

  double read_number(const Json& value, const std::string& path, Bound bound) const {
    const bool ok = is_finite_number(value) &&
                    (bound == Bound::Positive ? value.get<double>() > 0 : value.get<double>() >= 0);
    if (!ok) {
      fail(path, bound == Bound::Positive ? "expected a positive number"
                                          : "expected a non-negative number");
    }
    return value.get<double>();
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
    return geometry::pose_from_xyz_rpy(read_vec3(value.at("xyz"), path + ".xyz", false),
                                       read_vec3(value.at("rpy"), path + ".rpy", false));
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
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string object_path = index_path(path, i);
      SceneObject object = read_object(value[i], object_path);
      for (const SceneObject& earlier : objects) {
        if (earlier.id == object.id)
          fail(object_path + ".id", "duplicate id " + json_quoted(object.id));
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
      } else if (key == "radius" && shape_name == "cylinder") {
        object.shape.radius = read_number(element, field, Bound::Positive);
      } else if (key == "height" && shape_name == "cylinder") {
        object.shape.height = read_number(element, field, Bound::Positive);
      } else if (key == "vertices" && shape_name == "convex") {
        object.shape.vertices_O = read_vertices(element, field);
      } else if (contains(kBoxFields, key) || contains(kCylinderFields, key) ||
                 contains(kConvexFields, key)) {
        fail(field, "not a field of a " + json_quoted(shape_name));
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
    }
    try {
      (void)geometry::ConvexSolid::hull_of(vertices);
    } catch (const std::invalid_argument&) {
      fail(path, "the points do not span a solid (all coplanar)");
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
                                       [&](const auto& f) { return key == f.name; });
      if (field == std::end(kGripperFields)) fail(member_path(path, key), "unknown parameter");
      gripper.*(field->member) = read_number(element, member_path(path, key), field->bound);
    }
    if (gripper.closed_opening >= gripper.opening) {
      fail(member_path(path, "closed_opening"), "expected less than the opening");
    }
    if (2 * gripper.width_margin >= gripper.opening) {
      fail(member_path(path, "width_margin"), "expected less than half the opening");
    }
    return gripper;
  }

  PlanningParameters read_planning(const Json& value, const std::string& path) const {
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
                                       [&](const auto& f) { return key == f.name; });
      if (field == std::end(kPlanningFields)) fail(field_path, "unknown parameter");
      planning.*(field->member) = read_number(element, field_path, field->bound);
    }
    if (planning.min_push > planning.max_push) {
      fail(member_path(path, "max_push"), "expected at least min_push");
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

/// nlohmann's message without its "[json.exception...] parse error at line L, column C: " prefix.
std::string parse_problem(const std::string& what) {
  const std::size_t column = what.find("column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

Json parse_json(std::string_view text, const std::string& file) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& error) {
    throw SceneError(file + ": " + line_and_column(text, error.byte) + ": invalid JSON (" +
                     parse_problem(error.what()) + ")");
  } catch (const Json::exception& error) {  // e.g. a number too large for a double
    const std::string what = error.what();
    const std::size_t bracket = what.find("] ");
    throw SceneError(file + ": invalid JSON (" +
                     (bracket == std::string::npos ? what : what.substr(bracket + 2)) + ")");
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
  double bottom = 0;
  double top = 0;
};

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
  return index_path("objects", i) + " (" + json_quoted(scene.objects[i].id) + ")";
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
void snap_onto_supports(Scene& scene, std::vector<Body>& bodies, const SceneReader& reader) {
  const double tolerance = scene.planning.contact_tolerance;
  const double table_top = scene.table.top_z();
  std::vector<std::size_t> order(bodies.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return bodies[a].bottom < bodies[b].bottom;
  });
  std::vector<std::size_t> settled;
  std::vector<std::string> notes(bodies.size());  // in the objects' order
  for (const std::size_t i : order) {
    Body& body = bodies[i];
    double support_top = table_top;
    std::string support_name = "the table";
    if (std::abs(body.bottom - table_top) > tolerance) {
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
    settled.push_back(i);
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
                            const SceneReader& reader) {
  const double tolerance = scene.planning.contact_tolerance;
  std::vector<Bounds> bounds;
  for (const Body& body : bodies) bounds.push_back(bounds_of(body));
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      // Solids whose bounds overlap by at most the tolerance along an axis cannot overlap deeper.
      const Vec3 overlap =
          bounds[i].max.cwiseMin(bounds[j].max) - bounds[i].min.cwiseMax(bounds[j].min);
      if (overlap.minCoeff() <= tolerance) continue;
      const double depth = geometry::penetration_depth(bodies[i].solid, bodies[j].solid);
      if (depth > tolerance) {
        reader.fail_at_root(object_label(scene, i) + " and " + object_label(scene, j) +
                            " interpenetrate by " + millimetres(depth) + " mm");
      }
    }
  }
}

void settle(Scene& scene, const SceneReader& reader) {
  std::vector<Body> bodies;
  for (const SceneObject& object : scene.objects) {
    Body body{solid_of(object), {}, 0, 0};
    body.footprint = geometry::footprint(body.solid);
    body.bottom = body.solid.min_z();
    body.top = body.solid.max_z();
    bodies.push_back(std::move(body));
  }
  check_on_table(scene, bodies, reader);
  snap_onto_supports(scene, bodies, reader);
  check_interpenetration(scene, bodies, reader);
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
  const Json root = parse_json(json_text, file);
  const SceneReader reader(file);
  Scene scene = reader.read(root);
  settle(scene, reader);
  return scene;
}

Scene read_scene_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = common::read_text_file(path);
  } catch (const common::FileReadError& e) {
    throw SceneError(e.what());
  }
  return parse_scene(text, path.string());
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

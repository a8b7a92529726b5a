#include "tabula/viz/scene_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/common/utf8.hpp"

namespace tabula::viz {
namespace {

using geometry::Vec2;
using geometry::Vec3;

constexpr double kMarginMetres = 0.05;     ///< around the objects (or the table)
constexpr double kLegendPixels = 86;       ///< below the drawing
/// The legend's lines are this long: a narrower view is widened to hold them.
constexpr double kMinWidthPixels = 640;
constexpr double kArrowHeadPixels = 6;
constexpr const char* kGraspBlockColour = "#d62728";
constexpr const char* kPushBlockColour = "#1f77b4";
constexpr const char* kPushColour = "#2ca02c";
constexpr const char* kStepColour = "#9467bd";
constexpr const char* kReachColour = "#2ca02c";
constexpr const char* kBaseColour = "#444";
constexpr double kBaseMarkerPixels = 9;
// Label boxes from the text: an estimate of sans-serif advance widths (em fractions) and line
// heights, in pixels at the font sizes used.
constexpr double kCharWidthEm = 0.62;
constexpr double kNameFontPixels = 11;
constexpr double kIdFontPixels = 8;
constexpr double kCostFontPixels = 9;
constexpr double kLinePadPixels = 2;
/// Candidate label positions: rings of 8 directions, each ring this much farther out.
constexpr double kLabelRingPixels = 12;
constexpr int kLabelRings = 8;

class Canvas {
 public:
  /// The view: `extent` (world xy min, max) with the margin, at scale pixels per metre.
  Canvas(const scene::Table& table, const std::vector<Vec2>& extent, double scale) {
    const Vec3 c = table.X_WT.translation();
    const Vec3 ax = table.X_WT.linear().col(0) * table.size.x() / 2;
    const Vec3 ay = table.X_WT.linear().col(1) * table.size.y() / 2;
    const std::array<Vec3, 4> corners = {Vec3(c + ax + ay), Vec3(c + ax - ay), Vec3(c - ax - ay),
                                         Vec3(c - ax + ay)};
    for (const Vec3& corner : corners) table_corners_.push_back(corner.head<2>());
    const std::vector<Vec2>& points = extent.empty() ? table_corners_ : extent;
    min_ = max_ = points[0];
    for (const Vec2& p : points) {
      min_ = min_.cwiseMin(p);
      max_ = max_.cwiseMax(p);
    }
    Vec2 tmin = table_corners_[0], tmax = table_corners_[0];
    for (const Vec2& p : table_corners_) {
      tmin = tmin.cwiseMin(p);
      tmax = tmax.cwiseMax(p);
    }
    min_ -= Vec2::Constant(kMarginMetres);
    max_ += Vec2::Constant(kMarginMetres);
    const double table_side = (tmax - tmin).maxCoeff() + 2 * kMarginMetres;
    const double view_side = (max_ - min_).maxCoeff();
    scale_ = scale * std::clamp(table_side / view_side, 1.0, kMaxZoom);
    const double short_by = kMinWidthPixels / scale_ - (max_.x() - min_.x());
    if (short_by > 0) {
      min_.x() -= short_by / 2;
      max_.x() += short_by / 2;
    }
  }

  double width() const { return (max_.x() - min_.x()) * scale_; }
  double height() const { return (max_.y() - min_.y()) * scale_; }
  /// World xy → SVG pixels (y flipped so that world y points up).
  Vec2 map(const Vec2& p_W) const {
    return {(p_W.x() - min_.x()) * scale_, (max_.y() - p_W.y()) * scale_};
  }
  const std::vector<Vec2>& table_corners() const { return table_corners_; }
  double scale() const { return scale_; }

 private:
  double scale_ = 1;
  Vec2 min_, max_;
  std::vector<Vec2> table_corners_;
};

/// A label's box in pixels: top-left corner and size.
struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  bool overlaps(const Box& o) const {
    return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
  }
};

/// Greedy placement: the first candidate around `anchor` whose box overlaps none placed before
/// and stays in the drawing; else the anchor itself (the only overlap it allows).
class LabelPlacer {
 public:
  LabelPlacer(double width, double height) : width_(width), height_(height) {}

  /// The centre of the placed box of size (w, h) near `anchor` (pixels); remembers the box.
  Vec2 place(const Vec2& anchor, double w, double h) {
    std::vector<Vec2> candidates = {anchor};
    for (int ring = 1; ring <= kLabelRings; ++ring) {
      for (int k = 0; k < 8; ++k) {
        const double angle = -M_PI / 2 + k * M_PI / 4;  // above first, then clockwise
        const double r = ring * kLabelRingPixels;
        candidates.push_back(anchor + Vec2(std::cos(angle) * (r + w / 2), std::sin(angle) * (r + h / 2)));
      }
    }
    for (const Vec2& c : candidates) {
      const Box box{c.x() - w / 2, c.y() - h / 2, w, h};
      if (box.x < 0 || box.y < 0 || box.x + box.w > width_ || box.y + box.h > height_) continue;
      if (std::none_of(boxes_.begin(), boxes_.end(), [&](const Box& b) { return b.overlaps(box); })) {
        boxes_.push_back(box);
        return c;
      }
    }
    boxes_.push_back({anchor.x() - w / 2, anchor.y() - h / 2, w, h});
    return anchor;
  }
  const Box& last() const { return boxes_.back(); }

 private:
  double width_, height_;
  std::vector<Box> boxes_;
};

double text_width(const std::string& text, double font_pixels) {
  std::size_t characters = 0;  // code points, not bytes
  for (const char c : text) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return static_cast<double>(characters) * kCharWidthEm * font_pixels;
}

std::string box_attribute(const Box& b) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << " data-box=\"" << b.x << " " << b.y << " " << b.w
      << " " << b.h << "\"";
  return out.str();
}

std::string points(const Canvas& canvas, const std::vector<Vec2>& polygon) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  for (const Vec2& p : polygon) {
    const Vec2 q = canvas.map(p);
    out << q.x() << "," << q.y() << " ";
  }
  return out.str();
}

Vec2 centroid(const std::vector<Vec2>& polygon) {
  Vec2 sum = Vec2::Zero();
  for (const Vec2& p : polygon) sum += p;
  return polygon.empty() ? sum : Vec2(sum / static_cast<double>(polygon.size()));
}

void arrow(std::ostringstream& out, const Vec2& from, const Vec2& to, const char* colour,
           const char* dash, const std::string& title) {
  const Vec2 d = (to - from).normalized();
  const Vec2 n(-d.y(), d.x());
  const Vec2 a = to - d * kArrowHeadPixels + n * kArrowHeadPixels / 2;
  const Vec2 b = to - d * kArrowHeadPixels - n * kArrowHeadPixels / 2;
  out << "<g><title>" << xml_escape(title) << "</title><line x1=\"" << from.x() << "\" y1=\"" << from.y()
      << "\" x2=\"" << to.x() << "\" y2=\"" << to.y() << "\" stroke=\"" << colour
      << "\" stroke-width=\"1.5\"" << (dash[0] != '\0' ? std::string(" stroke-dasharray=\"") + dash + "\"" : "")
      << "/><polygon points=\"" << to.x() << "," << to.y() << " " << a.x() << "," << a.y() << " "
      << b.x() << "," << b.y() << "\" fill=\"" << colour << "\"/></g>\n";
}

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  common::for_each_code_point(text, [&out](char32_t cp, std::string_view bytes) {
    switch (cp) {
      case '&': out += "&amp;"; return;
      case '<': out += "&lt;"; return;
      case '>': out += "&gt;"; return;
      case '"': out += "&quot;"; return;
      case '\'': out += "&apos;"; return;
      default: break;
    }
    const bool allowed = cp == '\t' || cp == '\n' || cp == '\r' ||
                         (cp >= 0x20 && cp <= 0xD7FF) || (cp >= 0xE000 && cp <= 0xFFFD) ||
                         (cp >= 0x10000 && cp <= 0x10FFFF);
    if (allowed) {
      out += bytes;
    } else {
      out += common::kReplacementCharacter;
    }
  });
  return out;
}

namespace {

/// Beyond this distance (m) from the objects' box the base is not put into the view; its marker
/// is drawn at the view's edge instead, towards it.
constexpr double kBaseViewDistance = 0.6;

void draw_workspace(std::ostringstream& out, const Canvas& canvas,
                    const reachability::WorkspaceMap& map) {
  const auto polygons = map.outline();
  if (polygons.empty()) return;
  out << "<path class=\"reachable-outline\" d=\"";
  for (const auto& polygon : polygons) {
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Vec2 p = canvas.map(polygon[k]);
      out << (k == 0 ? "M" : "L") << p.x() << "," << p.y() << " ";
    }
    out << "Z ";
  }
  out << "\" fill=\"" << kReachColour << "\" fill-opacity=\"0.08\" fill-rule=\"evenodd\" stroke=\""
      << kReachColour << "\" stroke-width=\"1.2\" stroke-dasharray=\"6,4\"><title>where the arm "
      << "reaches a top-down grasp (" << xml_escape(map.info().robot) << ", fingertips "
      << std::setprecision(3) << map.parameters().grasp_height << " m above the table)"
      << std::setprecision(1) << "</title></path>\n";
}

void draw_base(std::ostringstream& out, const Canvas& canvas, const scene::Scene& scene,
               LabelPlacer& labels) {
  Vec2 p = canvas.map(scene.robot.X_WB.translation().head<2>());
  const bool off_view = p.x() < 0 || p.y() < 0 || p.x() > canvas.width() || p.y() > canvas.height();
  p = Vec2(std::clamp(p.x(), kBaseMarkerPixels, canvas.width() - kBaseMarkerPixels),
           std::clamp(p.y(), kBaseMarkerPixels, canvas.height() - kBaseMarkerPixels));
  const std::string name = scene.robot.model + (off_view ? " (base off view)" : "");
  out << "<g class=\"robot-base\"><title>robot base: " << xml_escape(scene.robot.model) << "</title>"
      << "<circle cx=\"" << p.x() << "\" cy=\"" << p.y() << "\" r=\"" << kBaseMarkerPixels
      << "\" fill=\"white\" stroke=\"" << kBaseColour << "\" stroke-width=\"2\"/>"
      << "<line x1=\"" << p.x() - kBaseMarkerPixels << "\" y1=\"" << p.y() << "\" x2=\""
      << p.x() + kBaseMarkerPixels << "\" y2=\"" << p.y() << "\" stroke=\"" << kBaseColour << "\"/>"
      << "<line x1=\"" << p.x() << "\" y1=\"" << p.y() - kBaseMarkerPixels << "\" x2=\"" << p.x()
      << "\" y2=\"" << p.y() + kBaseMarkerPixels << "\" stroke=\"" << kBaseColour << "\"/></g>\n";
  const double w = text_width(name, kNameFontPixels) + kLinePadPixels;
  const double h = kNameFontPixels + kLinePadPixels;
  const Vec2 c = labels.place(p + Vec2(0, kBaseMarkerPixels + h / 2 + 2), w, h);
  out << "<g class=\"label\"" << box_attribute(labels.last()) << "><text x=\"" << c.x()
      << "\" y=\"" << c.y() + kNameFontPixels / 2 - 1 << "\" text-anchor=\"middle\" fill=\""
      << kBaseColour << "\">" << xml_escape(name) << "</text></g>\n";
}

}  // namespace

std::string scene_svg(const scene::Scene& scene, const predicates::SymbolicState& state,
                      const clearing::ScenePlan* plan, const SvgOptions& options) {
  std::vector<Vec2> extent;
  for (const predicates::ObjectModel& m : state.objects) {
    extent.insert(extent.end(), m.footprint.begin(), m.footprint.end());
  }
  if (!extent.empty()) {
    Vec2 lo = extent[0], hi = extent[0];
    for (const Vec2& p : extent) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec2 base = scene.robot.X_WB.translation().head<2>();
    const Vec2 outside = (lo - base).cwiseMax(base - hi).cwiseMax(Vec2::Zero());
    if (outside.norm() <= kBaseViewDistance) extent.push_back(base);
  }
  const Canvas canvas(scene.table, extent, options.pixels_per_metre);
  LabelPlacer labels(canvas.width(), canvas.height());
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.width() << "\" height=\""
      << canvas.height() + kLegendPixels << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<polygon points=\"" << points(canvas, canvas.table_corners())
      << "\" fill=\"#f3ead8\" stroke=\"#8c6d3f\" stroke-width=\"2\"><title>table</title></polygon>\n";
  if (options.workspace != nullptr) draw_workspace(out, canvas, *options.workspace);

  std::map<int, std::vector<int>> steps_of;  // object → step numbers (1-based)
  if (plan != nullptr) {
    for (std::size_t i = 0; i < plan->steps.size(); ++i) {
      steps_of[plan->steps[i].object].push_back(static_cast<int>(i + 1));
    }
  }

  const int n = static_cast<int>(state.objects.size());
  std::vector<Vec2> centre(static_cast<std::size_t>(n));
  for (int o = 0; o < n; ++o) {
    const predicates::ObjectModel& m = state.objects[static_cast<std::size_t>(o)];
    centre[static_cast<std::size_t>(o)] = centroid(m.footprint);
    const bool graspable = state.grasps[static_cast<std::size_t>(o)].graspable;
    bool blocked = !state.grasps[static_cast<std::size_t>(o)].blockers.empty();
    // With several grasp candidates an object is grasp-blocked only when every candidate is.
    for (int g = 1; g < state.grasp_candidates(o); ++g) {
      blocked = blocked && !state.grasp_candidate(o, g).blockers.empty();
    }
    const char* fill = !graspable ? "#bdbdbd" : (blocked ? "#ffd59e" : "#c7e9c0");
    out << "<polygon points=\"" << points(canvas, m.footprint) << "\" fill=\"" << fill
        << "\" fill-opacity=\"0.85\" stroke=\"#333\" stroke-width=\"1\"><title>"
        << clearing::object_name(o) << " = " << xml_escape(m.id) << ", top " << std::setprecision(3) << m.top_z
        << " m" << std::setprecision(1) << "</title></polygon>\n";
  }
  if (state.actions.several_grasps()) {
    // Each grasp candidate: a line across the fingers' closing axis, green when free.
    for (int o = 0; o < n; ++o) {
      if (!state.grasps[static_cast<std::size_t>(o)].graspable) continue;
      for (int g = 0; g < state.grasp_candidates(o); ++g) {
        const predicates::GraspOption& grasp = state.grasp_candidate(o, g);
        const Vec2 at = grasp.X_WG.translation().head<2>();
        const Vec2 half = grasp.X_WG.linear().col(0).head<2>() * (grasp.width / 2);
        const Vec2 from = canvas.map(at - half);
        const Vec2 to = canvas.map(at + half);
        std::string title = "(grasp " + clearing::object_name(o) + " " +
                            clearing::grasp_pose_name(g) + ")";
        if (grasp.blockers.empty()) title += ": free";
        for (std::size_t i = 0; i < grasp.blockers.size(); ++i) {
          title += (i == 0 ? ": blocked by " : ", ") + clearing::object_name(grasp.blockers[i]);
        }
        out << "<line x1=\"" << from.x() << "\" y1=\"" << from.y() << "\" x2=\"" << to.x()
            << "\" y2=\"" << to.y() << "\" stroke=\""
            << (grasp.blockers.empty() ? kPushColour : kGraspBlockColour)
            << "\" stroke-width=\"2\" stroke-linecap=\"round\"><title>" << xml_escape(title)
            << "</title></line>\n";
      }
    }
  }
  for (const auto& [a, b] : state.on) {
    const Vec2 p = canvas.map(centre[static_cast<std::size_t>(a)]);
    out << "<circle cx=\"" << p.x() << "\" cy=\"" << p.y()
        << "\" r=\"4\" fill=\"none\" stroke=\"#333\"><title>"
        << xml_escape(clearing::object_name(a) + " on " + clearing::object_name(b))
        << "</title></circle>\n";
  }
  std::vector<std::pair<Vec2, std::string>> cost_labels;  // placed after the objects' labels
  if (options.show_pushes) {
    for (int o = 0; o < n; ++o) {
      for (int d = 0; d < state.push_directions(); ++d) {
        const predicates::PushOption& push = state.pushes[static_cast<std::size_t>(o)][static_cast<std::size_t>(d)];
        if (!push.offered) continue;
        const Vec2 from = canvas.map(centre[static_cast<std::size_t>(o)]);
        const Vec2 to = canvas.map(centre[static_cast<std::size_t>(o)] + push.direction_W.head<2>() * push.length);
        std::ostringstream title;
        title << "push " << clearing::object_name(o) << " " << clearing::direction_name(d) << ": "
              << std::setprecision(3) << push.length << " m, d_min ";
        if (std::isfinite(push.d_min)) {
          title << push.d_min << " m";
        } else {
          title << "≥ " << scene.planning.safe_distance << " m";
        }
        title << ", cost " << push.cost;
        arrow(out, from, to, kPushColour, "", title.str());
        cost_labels.emplace_back(to, std::to_string(push.cost));
      }
    }
  }
  if (options.show_blocks) {
    for (int o = 0; o < n; ++o) {
      for (int b : state.grasps[static_cast<std::size_t>(o)].blockers) {
        arrow(out, canvas.map(centre[static_cast<std::size_t>(b)]), canvas.map(centre[static_cast<std::size_t>(o)]),
              kGraspBlockColour, "5,3",
              "(block_grasp " + clearing::object_name(b) + " " + clearing::object_name(o) + ")");
      }
      std::map<int, std::string> push_blocks;  // blocker → directions
      for (int d = 0; d < state.push_directions(); ++d) {
        for (int b : state.pushes[static_cast<std::size_t>(o)][static_cast<std::size_t>(d)].blockers) {
          push_blocks[b] += " " + clearing::direction_name(d);
        }
      }
      for (const auto& [b, dirs] : push_blocks) {
        arrow(out, canvas.map(centre[static_cast<std::size_t>(b)]), canvas.map(centre[static_cast<std::size_t>(o)]),
              kPushBlockColour, "2,3",
              "(block_push " + clearing::object_name(b) + " " + clearing::object_name(o) + dirs + ")");
      }
    }
  }
  // Labels: the base's, every object's (steps, name, id), then the push costs.
  draw_base(out, canvas, scene, labels);
  for (int o = 0; o < n; ++o) {
    const Vec2 p = canvas.map(centre[static_cast<std::size_t>(o)]);
    struct Line {
      std::string text;
      double font;
      const char* fill;
      bool bold;
    };
    std::vector<Line> lines;
    auto it = steps_of.find(o);
    if (it != steps_of.end()) {
      std::string label;
      for (int step : it->second) label += (label.empty() ? "" : ",") + std::to_string(step);
      lines.push_back({"#" + label, kNameFontPixels, kStepColour, true});
    }
    lines.push_back({clearing::object_name(o), kNameFontPixels, "#000", true});
    lines.push_back({state.objects[static_cast<std::size_t>(o)].id, kIdFontPixels, "#000", false});
    double w = 0, h = 0;
    for (const Line& line : lines) {
      w = std::max(w, text_width(line.text, line.font));
      h += line.font + kLinePadPixels;
    }
    w += kLinePadPixels;
    const Vec2 c = labels.place(p, w, h);
    const Box& box = labels.last();
    out << "<g class=\"label\"" << box_attribute(box) << ">";
    if ((c - p).norm() > 1) {  // moved off the object: a thin line back to it
      out << "<line x1=\"" << p.x() << "\" y1=\"" << p.y() << "\" x2=\"" << c.x() << "\" y2=\""
          << c.y() << "\" stroke=\"#999\" stroke-width=\"0.7\"/>";
    }
    double y = box.y;
    for (const Line& line : lines) {
      y += line.font + kLinePadPixels;
      out << "<text x=\"" << c.x() << "\" y=\"" << y - kLinePadPixels - 1
          << "\" text-anchor=\"middle\" font-size=\"" << line.font << "\"" << (line.bold ? " font-weight=\"bold\"" : "")
          << " fill=\"" << line.fill << "\">" << xml_escape(line.text) << "</text>";
    }
    out << "</g>\n";
  }
  for (const auto& [tip, text] : cost_labels) {
    const double w = text_width(text, kCostFontPixels) + kLinePadPixels;
    const double h = kCostFontPixels + kLinePadPixels;
    const Vec2 c = labels.place(tip + Vec2(w / 2 + 2, -h / 2 - 2), w, h);
    out << "<g class=\"label\"" << box_attribute(labels.last()) << "><text x=\"" << c.x()
        << "\" y=\"" << c.y() + kCostFontPixels / 2 - 1 << "\" text-anchor=\"middle\" fill=\""
        << kPushColour << "\" font-size=\"9\">" << xml_escape(text) << "</text></g>\n";
  }
  const double y = canvas.height() + 18;
  out << "<text x=\"8\" y=\"" << y << "\">green: graspable; orange: grasp blocked; grey: ungraspable;"
      << " <tspan fill=\"" << kPushColour << "\">arrows: offered pushes (cost)</tspan></text>\n";
  out << "<text x=\"8\" y=\"" << y + 16 << "\"><tspan fill=\"" << kGraspBlockColour
      << "\">dashed: blocks the grasp of</tspan>; <tspan fill=\"" << kPushBlockColour
      << "\">dotted: blocks a push of</tspan>; <tspan fill=\"" << kStepColour
      << "\">#k: step k of the plan</tspan></text>\n";
  out << "<text x=\"8\" y=\"" << y + 32 << "\">circle: the robot's base"
      << (options.workspace != nullptr
              ? std::string("; <tspan fill=\"") + kReachColour +
                    "\">dashed outline: where the arm reaches a top-down grasp</tspan>"
              : std::string())
      << "</text>\n";
  if (plan != nullptr) {
    out << "<text x=\"8\" y=\"" << y + 48 << "\">plan: " << plan->steps.size() << " steps, cost "
        << plan->cost << (plan->optimal ? " (optimal)" : "") << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace tabula::viz

#include "tabula/viz/scene_svg.hpp"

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

constexpr double kMarginMetres = 0.05;     ///< around the table
constexpr double kLegendPixels = 70;       ///< below the drawing
constexpr double kArrowHeadPixels = 6;
constexpr const char* kGraspBlockColour = "#d62728";
constexpr const char* kPushBlockColour = "#1f77b4";
constexpr const char* kPushColour = "#2ca02c";
constexpr const char* kStepColour = "#9467bd";

class Canvas {
 public:
  Canvas(const scene::Table& table, double scale) : scale_(scale) {
    const Vec3 c = table.X_WT.translation();
    const Vec3 ax = table.X_WT.linear().col(0) * table.size.x() / 2;
    const Vec3 ay = table.X_WT.linear().col(1) * table.size.y() / 2;
    const std::array<Vec3, 4> corners = {Vec3(c + ax + ay), Vec3(c + ax - ay), Vec3(c - ax - ay),
                                         Vec3(c - ax + ay)};
    for (const Vec3& corner : corners) table_corners_.push_back(corner.head<2>());
    min_ = max_ = table_corners_[0];
    for (const Vec2& p : table_corners_) {
      min_ = min_.cwiseMin(p);
      max_ = max_.cwiseMax(p);
    }
    min_ -= Vec2::Constant(kMarginMetres);
    max_ += Vec2::Constant(kMarginMetres);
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
  double scale_;
  Vec2 min_, max_;
  std::vector<Vec2> table_corners_;
};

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

std::string scene_svg(const scene::Scene& scene, const predicates::SymbolicState& state,
                      const clearing::ScenePlan* plan, const SvgOptions& options) {
  const Canvas canvas(scene.table, options.pixels_per_metre);
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.width() << "\" height=\""
      << canvas.height() + kLegendPixels << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<polygon points=\"" << points(canvas, canvas.table_corners())
      << "\" fill=\"#f3ead8\" stroke=\"#8c6d3f\" stroke-width=\"2\"><title>table</title></polygon>\n";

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
        out << "<text x=\"" << to.x() + 2 << "\" y=\"" << to.y() - 2 << "\" fill=\"" << kPushColour
            << "\" font-size=\"9\">" << push.cost << "</text>\n";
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
  for (int o = 0; o < n; ++o) {
    const Vec2 p = canvas.map(centre[static_cast<std::size_t>(o)]);
    out << "<text x=\"" << p.x() << "\" y=\"" << p.y() + 4
        << "\" text-anchor=\"middle\" font-weight=\"bold\">" << xml_escape(clearing::object_name(o))
        << "</text>\n";
    out << "<text x=\"" << p.x() << "\" y=\"" << p.y() + 15 << "\" text-anchor=\"middle\" font-size=\"8\">"
        << xml_escape(state.objects[static_cast<std::size_t>(o)].id) << "</text>\n";
    auto it = steps_of.find(o);
    if (it != steps_of.end()) {
      std::string label;
      for (int s : it->second) label += (label.empty() ? "" : ",") + std::to_string(s);
      out << "<text x=\"" << p.x() << "\" y=\"" << p.y() - 8 << "\" text-anchor=\"middle\" fill=\""
          << kStepColour << "\" font-weight=\"bold\">#" << label << "</text>\n";
    }
  }
  const double y = canvas.height() + 18;
  out << "<text x=\"8\" y=\"" << y << "\">green: graspable; orange: grasp blocked; grey: ungraspable;"
      << " <tspan fill=\"" << kPushColour << "\">arrows: offered pushes (cost)</tspan></text>\n";
  out << "<text x=\"8\" y=\"" << y + 16 << "\"><tspan fill=\"" << kGraspBlockColour
      << "\">dashed: blocks the grasp of</tspan>; <tspan fill=\"" << kPushBlockColour
      << "\">dotted: blocks a push of</tspan>; <tspan fill=\"" << kStepColour
      << "\">#k: step k of the plan</tspan></text>\n";
  if (plan != nullptr) {
    out << "<text x=\"8\" y=\"" << y + 32 << "\">plan: " << plan->steps.size() << " steps, cost "
        << plan->cost << (plan->optimal ? " (optimal)" : "") << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace tabula::viz

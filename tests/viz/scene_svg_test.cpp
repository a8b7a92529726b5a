// Unit tests of the SVG writer's escaping (issue 11 item 10b): xml_escape on markup, quotes,
// invalid UTF-8 and XML-forbidden characters; scene_svg with hostile ids is well-formed XML.
#include <gtest/gtest.h>

#include <string>

#include "support/xml_check.hpp"
#include "tabula/geometry/pose.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene.hpp"
#include "tabula/viz/scene_svg.hpp"

namespace {

using namespace tabula;
using viz::xml_escape;

const std::string kReplacement = "\xEF\xBF\xBD";

TEST(XmlEscape, MarkupAndQuotesBecomeEntities) {
  EXPECT_EQ(xml_escape("<script>alert('x')</script>"),
            "&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt;");
  EXPECT_EQ(xml_escape("a & \"b\""), "a &amp; &quot;b&quot;");
  EXPECT_EQ(xml_escape("&amp;"), "&amp;amp;");  // not taken for an entity
  EXPECT_EQ(xml_escape("plain id_3"), "plain id_3");
  EXPECT_EQ(xml_escape(""), "");
}

TEST(XmlEscape, ValidUtf8AndAllowedControlsAreKept) {
  EXPECT_EQ(xml_escape("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x93\xA6"), "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x93\xA6");
  EXPECT_EQ(xml_escape("a\tb\nc\rd"), "a\tb\nc\rd");
}

TEST(XmlEscape, InvalidUtf8AndForbiddenCharactersAreReplaced) {
  EXPECT_EQ(xml_escape(std::string("a\0b", 3)), "a" + kReplacement + "b");
  EXPECT_EQ(xml_escape("\x01\x1F"), kReplacement + kReplacement);
  EXPECT_EQ(xml_escape("\xFF"), kReplacement);                                  // not a lead byte
  EXPECT_EQ(xml_escape("\x80x"), kReplacement + "x");                           // stray continuation
  EXPECT_EQ(xml_escape("\xC3"), kReplacement);                                  // truncated
  EXPECT_EQ(xml_escape("\xC0\xAF"), kReplacement + kReplacement);               // overlong
  EXPECT_EQ(xml_escape("\xED\xA0\x80"), kReplacement + kReplacement + kReplacement);  // surrogate
  EXPECT_EQ(xml_escape("\xF4\x90\x80\x80").find('\xF4'), std::string::npos);   // > U+10FFFF
  EXPECT_EQ(xml_escape("\xEF\xBF\xBE"), kReplacement);                          // U+FFFE
}

TEST(SceneSvg, HostileIdsGiveWellFormedXml) {
  scene::Scene scene;
  scene.table.X_WT = geometry::pose_from_xyz_rpy({0, 0, 0.74}, {0, 0, 0});
  scene.table.size = {1.0, 1.0};
  const char* const ids[] = {"<script>alert(1)</script>", "a & b \"c\" 'd'", "bad\xFF\x01utf8",
                             "line\nbreak ]]>"};
  double x = -0.3;
  for (const char* id : ids) {
    scene::SceneObject object;
    object.id = id;
    object.shape.kind = scene::ShapeKind::Box;
    object.shape.size = {0.05, 0.05, 0.06};
    object.X_WO = geometry::pose_from_xyz_rpy({x, 0, 0.77}, {0, 0, 0});
    scene.objects.push_back(object);
    x += 0.1;  // close: block relations drawn too
  }
  const predicates::SymbolicState state = predicates::compute_predicates(scene);
  const std::string svg = viz::scene_svg(scene, state, nullptr);
  EXPECT_EQ(test::xml_problem(svg), "");
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find('\xFF'), std::string::npos);
  EXPECT_EQ(svg.find('\x01'), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("a &amp; b &quot;c&quot; &apos;d&apos;"), std::string::npos);
  EXPECT_NE(svg.find("bad" + kReplacement + kReplacement + "utf8"), std::string::npos);
}

}  // namespace

// Unit tests of the PDDL naming (issue 11 item 10a): object names are always valid PDDL names
// whatever the ids, and id_for_comment writes any id as one comment line.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "tabula/clearing/pddl_problem.hpp"

namespace {

using tabula::clearing::direction_name;
using tabula::clearing::id_for_comment;
using tabula::clearing::object_name;

TEST(PddlNames, ObjectAndDirectionNamesAreValidPddlNames) {
  // A PDDL name: a letter, then letters, digits, '-' or '_'.
  auto valid = [](const std::string& name) {
    if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
    for (char c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
    }
    return true;
  };
  for (int i : {0, 1, 9, 10, 12345, 2147483647}) EXPECT_TRUE(valid(object_name(i))) << i;
  for (int d = 0; d < 4; ++d) EXPECT_TRUE(valid(direction_name(d)));
  EXPECT_EQ(object_name(12345), "o12345");  // reversible: the number is the scene index
}

TEST(IdForComment, PlainIdsAreWrittenAsTheyAre) {
  EXPECT_EQ(id_for_comment("obj6"), "obj6");
  EXPECT_EQ(id_for_comment("red mug (left) <b> & caf\xC3\xA9"), "red mug (left) <b> & caf\xC3\xA9");
}

TEST(IdForComment, OtherIdsAreJsonStringLiteralsOnOneLine) {
  EXPECT_EQ(id_for_comment("a\nb"), "\"a\\nb\"");
  EXPECT_EQ(id_for_comment("a\r\n(grasp o1)"), "\"a\\r\\n(grasp o1)\"");
  EXPECT_EQ(id_for_comment("say \"hi\""), "\"say \\\"hi\\\"\"");
  EXPECT_EQ(id_for_comment("back\\slash"), "\"back\\\\slash\"");
  EXPECT_EQ(id_for_comment(std::string("nul\0x", 5)), "\"nul\\u0000x\"");
  EXPECT_EQ(id_for_comment("tab\there\x7F"), "\"tab\\there\\u007f\"");
  EXPECT_EQ(id_for_comment("sep\xE2\x80\xA8"), "\"sep\\u2028\"");
  EXPECT_EQ(id_for_comment("bad\xFF"), "\"bad\xEF\xBF\xBD\"");
  EXPECT_EQ(id_for_comment(""), "\"\"");
  EXPECT_EQ(id_for_comment(" padded "), "\" padded \"");
  // Whatever the id, the result holds no line break.
  for (const char* id : {"x\ny", "x\ry", "\n\n\n", "\xC2\x85"}) {
    const std::string written = id_for_comment(id);
    EXPECT_EQ(written.find('\n'), std::string::npos) << written;
    EXPECT_EQ(written.find('\r'), std::string::npos) << written;
  }
}

}  // namespace

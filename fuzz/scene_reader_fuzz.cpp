// libFuzzer target for the scene file reader (see fuzz/README.md).
//
// The input is a scene file's text. parse_scene must either throw SceneError (the program's
// exit 31, one line naming the field) or return a scene; a returned scene must survive the round
// trip: write_scene, parse the text again, and write the same text. Any other exception, a
// crash, a sanitizer report or a round-trip difference is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "tabula/scene/scene_io.hpp"

namespace {

[[noreturn]] void round_trip_failed(const std::string& detail, const std::string& written) {
  std::fprintf(stderr, "round trip of the scene failed: %s\n--- written text:\n%s\n",
               detail.c_str(), written.c_str());
  __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  tabula::scene::Scene scene;
  try {
    scene = tabula::scene::parse_scene(text, "fuzz.json");
  } catch (const tabula::scene::SceneError&) {
    return 0;
  }
  const std::string written = tabula::scene::write_scene(scene);
  tabula::scene::Scene again;
  try {
    again = tabula::scene::parse_scene(written, "written.json");
  } catch (const tabula::scene::SceneError& e) {
    round_trip_failed(std::string("re-parse: ") + e.what(), written);
  }
  if (tabula::scene::write_scene(again) != written) {
    round_trip_failed("written text differs on the second write", written);
  }
  return 0;
}

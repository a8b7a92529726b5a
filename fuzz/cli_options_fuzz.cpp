// libFuzzer target for the command line's option parsing (see fuzz/README.md).
//
// The input is a command line: words separated by NUL bytes or newlines (argv[0] is "tabula").
// It is parsed as `tabula` parses it (cli::build_command_line, then CLI11), but the
// chosen command is never run, so no file is read or written. Parsing may reject the words
// (a CLI::Error, exit 30 in the program) or choose a command; anything else — a crash, another
// exception, a sanitizer report, or a successful parse that chose no command — is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"tabula"};
  std::string word;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == '\n') {
      words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());

  // Built once: constructing the application (about 50 options with their checks) costs more
  // than parsing under the sanitizers. clear() resets every count and result of the previous
  // parse; what remains are the bound argument values, which no check of the parse reads, so
  // each input is parsed as a fresh application would parse it.
  static tabula::cli::SelectedCommand selected;
  static CLI::App& app = [] () -> CLI::App& {
    static CLI::App built{"", "tabula"};
    tabula::cli::build_command_line(built, selected);
    return built;
  }();
  selected = {};
  app.clear();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error&) {
    return 0;  // rejected: the program says why and exits 30 (or prints help/version)
  }
  if (!selected.run || selected.name.empty()) {
    std::fprintf(stderr, "a command line parsed without choosing a command\n");
    __builtin_trap();
  }
  return 0;
}

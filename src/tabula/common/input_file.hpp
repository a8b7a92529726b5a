// tabula::common — reading an input file whole, with the operating system's reason on failure.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace tabula::common {

/// An input file that cannot be read. what() is "PATH: cannot read: REASON", the reason in the
/// OS's words ("No such file or directory", "Permission denied", "Is a directory").
class FileReadError : public std::runtime_error {
 public:
  FileReadError(const std::filesystem::path& path, const std::string& reason)
      : std::runtime_error(path.string() + ": cannot read: " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// The bytes of the file at `path` (a regular file, a FIFO or a device such as /dev/stdin).
/// Throws FileReadError; a directory is refused before it is opened.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace tabula::common

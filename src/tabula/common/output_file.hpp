// tabula::common — the one way tabula writes files (plan files, scenes, SVG, PDDL, reports).
//
// A regular file is never written in place: the text goes to a unique temporary file in the
// target's directory (`.NAME.tabula-XXXXXX`, created with O_EXCL, so a user's own `NAME.tmp` or
// any other file is never touched), is written and closed (every step checked; fsync'ed too when
// it replaces a file, so that a system crash cannot leave an empty file where the old one was),
// and is renamed over the target. A reader sees the old file or the new one, never half of it;
// on any failure the temporary file is removed and the target is unchanged. (fsync costs ~7 ms
// a file on the development machine's ext4, so new files, e.g. a new report's SVGs, skip it.)
//   - Permissions: an existing target's permission bits (0777) are kept; a new file gets
//     0666 & ~umask, as a plain open() would give. Owner and group are the writer's.
//   - Symlinks are followed to their final target, which is written (the links stay links).
//   - A target that exists and is not a regular file (a device such as /dev/null or /dev/full,
//     a FIFO, /dev/stdout) is opened and written directly, as a shell redirection would; its
//     write errors (ENOSPC from /dev/full) are reported. A directory fails with "Is a directory".
//   - A hard link: the rename replaces this directory entry only, so the target gets a new inode
//     and the file's other names keep the old text (as with every atomic-rename writer: editors,
//     rsync). Use the other name, or a symlink, to share one file.
//   - Inputs: an output that is the same file (st_dev and st_ino, symlinks and hard links
//     included) as one of the command's inputs is refused before anything is written.
// Errors are OutputError, one line: "FILE: cannot write: REASON" with the OS's words (strerror),
// or "FILE: refusing to overwrite the input INPUT". The CLI maps them to exit 33.
#pragma once

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tabula::common {

/// An output cannot be written, or would overwrite an input. what(): one line naming the file.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The files a command reads, identified by device and inode when registered (symlinks
/// followed). A path that does not exist (yet) is not registered: nothing can overwrite it.
class InputFiles {
 public:
  InputFiles() = default;
  InputFiles(std::initializer_list<std::filesystem::path> paths);
  void add(const std::filesystem::path& path);

  /// Throws OutputError("OUTPUT: refusing to overwrite the input INPUT") when `output` (symlinks
  /// followed) is one of the inputs. A missing output is fine.
  void check(const std::filesystem::path& output) const;

 private:
  struct File {
    unsigned long long device;
    unsigned long long inode;
    std::string path;
  };
  std::vector<File> files_;
};

/// Writes `text` to `path` as described above. Throws OutputError.
void write_file(const std::filesystem::path& path, std::string_view text,
                const InputFiles& inputs = {});

/// Removes a stale output: only a regular file (not a symlink, device, FIFO or directory) at
/// `path`, and never an input. Returns whether a file was removed; a missing path is fine.
/// Throws OutputError when the file is an input or cannot be removed.
bool remove_stale_file(const std::filesystem::path& path, const InputFiles& inputs = {});

/// Several outputs written all or none: single files and whole directories. commit() checks
/// every target against the inputs, prepares every regular file as a temporary file (and a new
/// directory as a temporary directory beside it), writes the special files (devices, FIFOs),
/// then renames everything into place and removes the stale names. A failure before the renames
/// leaves the file system as it was; the renames themselves (same directory, already prepared)
/// only fail when the disk does; then the files renamed before the failure stay.
class StagedOutputs {
 public:
  /// Names an output directory's format owns: these, and only these, are removed from an
  /// existing directory when this run does not write them (a stale sas_plan, old step-NNN.svg).
  using OwnedNames = std::function<bool(std::string_view name)>;

  explicit StagedOutputs(InputFiles inputs = {});

  /// One file, written as write_file() does.
  void add_file(std::filesystem::path path, std::string text);

  /// A directory holding exactly `files` (names without '/') of the format that owns `owned`.
  /// A new directory (missing parents are created) is filled beside its final name and renamed
  /// into place, so it appears whole; into an existing one each file is staged as above and the
  /// owned names this run does not write are removed (files tabula did not write are kept).
  /// A trailing slash ("report/") names the same directory.
  void add_directory(std::filesystem::path dir,
                     std::vector<std::pair<std::string, std::string>> files, OwnedNames owned);

  /// Writes everything or nothing (see above). Throws OutputError. Call once.
  void commit();

 private:
  struct File {
    std::filesystem::path path;
    std::string text;
  };
  struct Directory {
    std::filesystem::path path;
    std::vector<std::pair<std::string, std::string>> files;
    OwnedNames owned;
  };
  InputFiles inputs_;
  std::vector<File> files_;
  std::vector<Directory> directories_;
};

/// Routes std::cout through a buffer of its own that writes to file descriptor 1 and remembers
/// the first write error, so that flush_stdout() can give the OS's reason even when the error
/// happened long before (a full disk under a long listing). Call once, first thing in main();
/// afterwards std::cout must not be mixed with C's stdout (printf). On a terminal each output
/// is written at once; data still buffered at exit is written when the streams are flushed.
void watch_stdout();

/// Flushes std::cout (and C's stdout) and checks that everything written to it reached the
/// file: throws OutputError("stdout: cannot write: REASON"), e.g. "No space left on device" for
/// `> /dev/full`, "Bad file descriptor" for a closed stdout. Without watch_stdout() an error
/// that happened before this call has no known reason ("Input/output error").
void flush_stdout();

}  // namespace tabula::common

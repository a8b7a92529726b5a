#include "tabula/common/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <set>

namespace tabula::common {
namespace {

namespace fs = std::filesystem;

/// Symlinks followed before giving up with ELOOP (the kernel's own limit, MAXSYMLINKS).
constexpr int kMaxSymlinks = 40;
/// Tries at a fresh temporary name before giving up (each collision is 1 in 62^6).
constexpr int kMaxNameTries = 100;
/// Random characters in a temporary name, as mkstemp's XXXXXX.
constexpr int kRandomChars = 6;
/// Bytes of the target's name kept in the temporary name: NAME_MAX (255) minus the 15 bytes of
/// ".", ".tabula-" and the random part, with a margin.
constexpr std::size_t kMaxStemBytes = 200;
/// Permission bits kept from a replaced file (not setuid/setgid/sticky: a rewritten file is new).
constexpr mode_t kPermissionBits = 0777;
/// Mode of a new file or directory before the umask, as open()/mkdir() callers commonly pass.
constexpr mode_t kNewFileMode = 0666;
constexpr mode_t kNewDirectoryMode = 0777;

OutputError os_error(const fs::path& path, int error) {
  return OutputError(path.string() + ": cannot write: " + std::strerror(error));
}

/// `path` with its symlinks followed to the final target (which need not exist).
fs::path resolve_symlinks(fs::path path) {
  for (int hops = 0; hops <= kMaxSymlinks; ++hops) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
    std::string link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX), '\0');
    const ssize_t n = ::readlink(path.c_str(), link.data(), link.size());
    if (n < 0) throw os_error(path, errno);
    link.resize(static_cast<std::size_t>(n));
    const fs::path next(link);
    path = next.is_absolute() ? next : path.parent_path() / next;
  }
  throw os_error(path, ELOOP);
}

/// The directory a path's entry lives in ("." for a bare name).
fs::path directory_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

/// "report/" and "report" name the same directory.
fs::path without_trailing_slash(fs::path path) {
  while (path.has_relative_path() && path.filename().empty()) path = path.parent_path();
  return path;
}

/// A fresh name `.STEM.tabula-XXXXXX` in `dir`; `create` makes it (O_EXCL semantics) and returns
/// false on EEXIST, so that another file is never taken over.
fs::path unique_sibling(const fs::path& dir, const std::string& name, const fs::path& shown,
                        const std::function<bool(const fs::path&)>& create) {
  static constexpr char kAlphabet[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  thread_local std::mt19937_64 random(std::random_device{}() ^
                                      static_cast<std::uint64_t>(::getpid()));
  std::uniform_int_distribution<std::size_t> pick(0, sizeof kAlphabet - 2);
  const std::string stem = name.substr(0, kMaxStemBytes);
  for (int attempt = 0; attempt < kMaxNameTries; ++attempt) {
    std::string suffix;
    for (int i = 0; i < kRandomChars; ++i) suffix += kAlphabet[pick(random)];
    fs::path candidate = dir / ("." + stem + ".tabula-" + suffix);
    if (create(candidate)) return candidate;
  }
  throw os_error(shown, EEXIST);
}

/// Writes all of `text` to `fd`; returns 0 or the errno.
int write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

/// A directory entry created under a fresh name beside its target, renamed into place by
/// rename_to; until then the owner's destructor removes it.
class TempEntry {
 public:
  TempEntry(const TempEntry&) = delete;
  TempEntry& operator=(const TempEntry&) = delete;
  const fs::path& path() const { return path_; }
  /// Renames it over `target`; throws OutputError (the owner then removes it) on failure.
  void rename_to(const fs::path& target) {
    if (::rename(path_.c_str(), target.c_str()) != 0) throw os_error(shown_, errno);
    released_ = true;
  }

 protected:
  explicit TempEntry(const fs::path& shown) : shown_(shown) {}
  ~TempEntry() = default;
  fs::path shown_;
  fs::path path_;
  bool released_ = false;
};

/// A file created under a fresh name, removed again unless released (after its rename).
class TempFile : public TempEntry {
 public:
  /// Creates `.NAME.tabula-XXXXXX` beside `target` and writes `text` into it (closed);
  /// `mode`: the permission bits of the file it replaces (then it is fsync'ed too, so that a
  /// crash cannot leave an empty file where the old one was), or none for a new file
  /// (0666 & ~umask). Errors name `shown` (the path the user gave).
  TempFile(const fs::path& target, const fs::path& shown, std::string_view text,
           std::optional<mode_t> mode)
      : TempEntry(shown) {
    int fd = -1;
    path_ = unique_sibling(
        directory_of(target), target.filename().string(), shown, [&](const fs::path& p) {
          fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, kNewFileMode);
          if (fd >= 0) return true;
          if (errno == EEXIST) return false;
          throw os_error(shown, errno);
        });
    int error = write_all(fd, text);
    if (error == 0 && mode && ::fchmod(fd, *mode) != 0) error = errno;
    if (error == 0 && mode && ::fsync(fd) != 0) error = errno;
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error != 0) {
      ::unlink(path_.c_str());
      throw os_error(shown, error);
    }
  }
  ~TempFile() {
    if (!released_) ::unlink(path_.c_str());
  }
};

/// A directory created under a fresh name beside its target, removed with its contents unless
/// released (after its rename).
class TempDirectory : public TempEntry {
 public:
  TempDirectory(const fs::path& target, const fs::path& shown) : TempEntry(shown) {
    path_ = unique_sibling(directory_of(target), target.filename().string(), shown,
                           [&](const fs::path& p) {
                             if (::mkdir(p.c_str(), kNewDirectoryMode) == 0) return true;
                             if (errno == EEXIST) return false;
                             throw os_error(shown, errno);
                           });
  }
  ~TempDirectory() {
    if (released_) return;
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
};

/// Parent directories created for a new output directory, removed again (when still empty)
/// unless the output was committed.
class CreatedDirectories {
 public:
  CreatedDirectories() = default;
  CreatedDirectories(const CreatedDirectories&) = delete;
  CreatedDirectories& operator=(const CreatedDirectories&) = delete;
  ~CreatedDirectories() {
    if (released_) return;
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) ::rmdir(it->c_str());
  }
  /// Creates `dir` and its missing ancestors.
  void create(const fs::path& dir) {
    std::vector<fs::path> missing;
    for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
      struct stat st {};
      if (::stat(p.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode)) throw os_error(p, ENOTDIR);
        break;
      }
      if (errno != ENOENT) throw os_error(p, errno);
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (::mkdir(it->c_str(), kNewDirectoryMode) != 0 && errno != EEXIST) {
        throw os_error(*it, errno);
      }
      created_.push_back(*it);
    }
  }
  void release() { released_ = true; }

 private:
  std::vector<fs::path> created_;
  bool released_ = false;
};

/// What is at a target path (symlinks already followed).
struct Target {
  fs::path path;
  bool exists = false;
  struct stat st {};
  /// STDOUT_FILENO or STDERR_FILENO when the target is the file one of them is open on.
  int standard_stream = -1;
};

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

/// The standard stream (1 or 2) open on the file `st` describes, or -1.
int standard_stream_on(const struct stat& st) {
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    struct stat stream {};
    if (::fstat(fd, &stream) == 0 && same_file(stream, st)) return fd;
  }
  return -1;
}

Target inspect(const fs::path& path) {
  Target t;
  // A special file is opened by the name given: the kernel follows every link, /proc's
  // /dev/stdout -> /proc/self/fd/1 -> "pipe:[123]" included, which readlink cannot.
  if (::stat(path.c_str(), &t.st) == 0 && !S_ISREG(t.st.st_mode)) {
    t.path = path;
    t.exists = true;
    return t;
  }
  // The regular file stdout or stderr is redirected to (`--svg /dev/stdout > out.txt`): written
  // through that descriptor, at its position, never replaced (which would cut the shell's
  // descriptor off the file and lose what it holds and what comes after).
  if (::stat(path.c_str(), &t.st) == 0) {
    t.standard_stream = standard_stream_on(t.st);
    if (t.standard_stream >= 0) {
      t.path = path;
      t.exists = true;
      return t;
    }
  }
  t.path = resolve_symlinks(path);
  if (::stat(t.path.c_str(), &t.st) == 0) {
    t.exists = true;
  } else if (errno != ENOENT) {
    throw os_error(path, errno);
  }
  return t;
}

/// Writes `text` to a standard stream's descriptor, after what std::cout holds for it.
void write_to_stream(const fs::path& shown, int fd, std::string_view text) {
  std::cout.flush();
  const int error = write_all(fd, text);
  if (error != 0) throw os_error(shown, error);
}

/// Opens `path` with `flags`, writes all of `text` and closes it; errors name `shown`.
void write_opened(const fs::path& shown, const fs::path& path, int flags, std::string_view text) {
  const int fd = ::open(path.c_str(), flags, kNewFileMode);
  if (fd < 0) throw os_error(shown, errno);
  int error = write_all(fd, text);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw os_error(shown, error);
}

/// Writes `text` into an existing non-regular file (device, FIFO) as a redirection would.
void write_directly(const fs::path& shown, const fs::path& path, std::string_view text) {
  write_opened(shown, path, O_WRONLY | O_CLOEXEC | O_NOCTTY, text);
}

/// Writes a new file in a directory nobody else sees yet (no temporary name needed).
void write_new_file(const fs::path& shown, const fs::path& path, std::string_view text) {
  write_opened(shown, path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, text);
}

/// Bytes std::cout collects before a write(2) under watch_stdout() (the size of a pipe buffer).
constexpr std::size_t kStdoutBufferBytes = 64 * 1024;

/// std::cout's buffer under watch_stdout(): writes to fd 1 and keeps the first errno.
class WatchedStdout : public std::streambuf {
 public:
  // Not value-initialised: zeroing 64 KB touched 16 pages at every start, for short outputs.
  WatchedStdout() : buffer_(std::make_unique_for_overwrite<char[]>(kStdoutBufferBytes)) {
    reset();
  }
  int first_error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (drain() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain(); }

 private:
  void reset() { setp(buffer_.get(), buffer_.get() + kStdoutBufferBytes); }
  /// Writes what is buffered; after an error the rest is dropped (the error is what counts).
  int drain() {
    const std::string_view pending(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    reset();
    if (error_ != 0) return -1;
    error_ = write_all(STDOUT_FILENO, pending);
    return error_ != 0 ? -1 : 0;
  }
  std::unique_ptr<char[]> buffer_;
  int error_ = 0;
};

/// The watched buffer, once watch_stdout() ran. Never destroyed: std::cout is flushed at exit,
/// after static objects are gone.
WatchedStdout* watched_stdout = nullptr;

void check_name(const fs::path& dir, const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw OutputError((dir / name).string() + ": cannot write: not a plain file name");
  }
}

}  // namespace

InputFiles::InputFiles(std::initializer_list<fs::path> paths) {
  for (const fs::path& p : paths) add(p);
}

void InputFiles::add(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // missing: its reader reports it
  files_.push_back({static_cast<unsigned long long>(st.st_dev),
                    static_cast<unsigned long long>(st.st_ino), path.string()});
}

void InputFiles::check(const fs::path& output) const {
  struct stat st {};
  if (files_.empty() || ::stat(output.c_str(), &st) != 0) return;
  for (const File& f : files_) {
    if (f.device == static_cast<unsigned long long>(st.st_dev) &&
        f.inode == static_cast<unsigned long long>(st.st_ino)) {
      throw OutputError(output.string() + ": refusing to overwrite the input " + f.path);
    }
  }
}

void write_file(const fs::path& path, std::string_view text, const InputFiles& inputs) {
  StagedOutputs outputs(inputs);
  outputs.add_file(path, std::string(text));
  outputs.commit();
}

bool remove_stale_file(const fs::path& path, const InputFiles& inputs) {
  inputs.check(path);
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;
    throw os_error(path, errno);
  }
  if (!S_ISREG(st.st_mode)) return false;
  if (::unlink(path.c_str()) != 0) throw os_error(path, errno);
  return true;
}

StagedOutputs::StagedOutputs(InputFiles inputs) : inputs_(std::move(inputs)) {}

void StagedOutputs::add_file(fs::path path, std::string text) {
  files_.push_back({std::move(path), std::move(text)});
}

void StagedOutputs::add_directory(fs::path dir,
                                  std::vector<std::pair<std::string, std::string>> files,
                                  OwnedNames owned) {
  directories_.push_back(
      {without_trailing_slash(std::move(dir)), std::move(files), std::move(owned)});
}

void StagedOutputs::commit() {
  // 0. A file inside one of the output directories (`--pddl-out D --svg D/scene.svg`) is
  // written with it, so that it also works when the directory is new.
  for (auto file = files_.begin(); file != files_.end();) {
    const fs::path parent = fs::absolute(file->path).lexically_normal().parent_path();
    const auto owner = std::find_if(directories_.begin(), directories_.end(), [&](const Directory& d) {
      return fs::absolute(d.path).lexically_normal() == parent;
    });
    if (owner == directories_.end() || !file->path.has_filename()) {
      ++file;
      continue;
    }
    owner->files.emplace_back(file->path.filename().string(), std::move(file->text));
    file = files_.erase(file);
  }

  // 1. Nothing is written when any output is an input.
  for (const File& f : files_) inputs_.check(f.path);
  for (const Directory& d : directories_) {
    for (const auto& [name, text] : d.files) {
      check_name(d.path, name);
      inputs_.check(d.path / name);
    }
  }

  // 2. Prepare: every regular file as a temporary file, every new directory filled beside it.
  // Declaration order = reverse destruction order: on failure temporary files and directories
  // go first, then the parents created for them.
  CreatedDirectories parents;
  std::vector<std::pair<std::unique_ptr<TempDirectory>, fs::path>> new_directories;
  std::vector<std::pair<std::unique_ptr<TempFile>, fs::path>> replacements;
  struct Special {
    fs::path shown, path;
    const std::string* text;
    int standard_stream;
  };
  std::vector<Special> specials;
  std::vector<fs::path> stale;
  // Each target once: two outputs naming one file would leave only one of them.
  std::set<std::string> targets;
  const auto claim = [&](const fs::path& shown, const Target& t) {
    const std::string key = t.exists ? "inode " + std::to_string(t.st.st_dev) + ":" +
                                           std::to_string(t.st.st_ino)
                                     : "path " + fs::absolute(t.path).lexically_normal().string();
    if (!targets.insert(key).second) {
      throw OutputError(shown.string() + ": cannot write: named by two outputs of this command");
    }
  };

  const auto stage = [&](const fs::path& shown, const std::string& text) {
    const Target t = inspect(shown);
    if (t.exists && S_ISDIR(t.st.st_mode)) throw os_error(shown, EISDIR);
    claim(shown, t);
    if (t.exists && (!S_ISREG(t.st.st_mode) || t.standard_stream >= 0)) {
      specials.push_back({shown, t.path, &text, t.standard_stream});
      return;
    }
    std::optional<mode_t> mode;
    if (t.exists) mode = t.st.st_mode & kPermissionBits;
    replacements.emplace_back(std::make_unique<TempFile>(t.path, shown, text, mode), t.path);
  };

  for (const File& f : files_) stage(f.path, f.text);
  for (const Directory& d : directories_) {
    const Target t = inspect(d.path);
    if (t.exists && !S_ISDIR(t.st.st_mode)) throw os_error(d.path, ENOTDIR);
    if (t.exists) {
      std::set<std::string> written;
      for (const auto& [name, text] : d.files) {
        stage(d.path / name, text);
        written.insert(name);
      }
      std::error_code ec;
      for (const fs::directory_entry& entry : fs::directory_iterator(t.path, ec)) {
        const std::string name = entry.path().filename().string();
        if (written.count(name) != 0 || !d.owned || !d.owned(name)) continue;
        std::error_code kind_ec;
        if (entry.is_regular_file(kind_ec) && !entry.is_symlink(kind_ec)) {
          inputs_.check(entry.path());
          stale.push_back(entry.path());
        }
      }
      if (ec) throw os_error(d.path, ec.value());
    } else {
      parents.create(directory_of(t.path));
      auto temp = std::make_unique<TempDirectory>(t.path, d.path);
      for (const auto& [name, text] : d.files) {
        claim(d.path / name, inspect(t.path / name));
        write_new_file(d.path / name, temp->path() / name, text);
      }
      new_directories.emplace_back(std::move(temp), t.path);
    }
  }

  // 3. Special files (their write errors, /dev/full's ENOSPC, come before any rename).
  for (const Special& s : specials) {
    if (s.standard_stream >= 0) {
      write_to_stream(s.shown, s.standard_stream, *s.text);
    } else {
      write_directly(s.shown, s.path, *s.text);
    }
  }

  // 4. Into place, then the stale names go.
  for (auto& [temp, target] : replacements) temp->rename_to(target);
  for (auto& [temp, target] : new_directories) temp->rename_to(target);
  parents.release();
  for (const fs::path& p : stale) {
    if (::unlink(p.c_str()) != 0 && errno != ENOENT) throw os_error(p, errno);
  }
}

void watch_stdout() {
  if (watched_stdout != nullptr) return;
  std::cout.flush();
  std::fflush(stdout);
  watched_stdout = new WatchedStdout();  // NOLINT: intentionally never freed (see above)
  std::cout.rdbuf(watched_stdout);
  // On a terminal every line shows at once (progress lines), as C's line-buffered stdout does.
  if (::isatty(STDOUT_FILENO) != 0) std::cout.setf(std::ios::unitbuf);
}

void flush_stdout() {
  if (watched_stdout != nullptr) {
    std::cout.flush();
    const int error = watched_stdout->first_error();
    if (error != 0 || !std::cout) {
      throw OutputError(std::string("stdout: cannot write: ") +
                        std::strerror(error != 0 ? error : EIO));
    }
    return;
  }
  errno = 0;
  std::cout.flush();
  int error = errno;
  const bool stream_failed = !std::cout;
  if (std::fflush(stdout) != 0) error = errno;
  if (stream_failed || std::ferror(stdout) != 0) {
    throw OutputError(std::string("stdout: cannot write: ") +
                      std::strerror(error != 0 ? error : EIO));
  }
}

}  // namespace tabula::common

#include "render/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>  // renameat2
#include <cstring>
#include <optional>
#include <random>
#include <set>
#include <utility>

#include "common/error.h"

namespace coverbal::render {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPrefix = ".coverbal-";
constexpr std::size_t kIdDigits = 16;
// Symlinks followed from OUTDIR at most (the kernel's own limit).
constexpr int kMaxSymlinks = 40;

[[noreturn]] void fail(const std::string& what, const fs::path& path, int err) {
  throw Error(what + " " + path.string() + (err != 0 ? std::string(": ") + std::strerror(err) : ""));
}

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd_ = std::exchange(o.fd_, -1);
    }
    return *this;
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }
  explicit operator bool() const { return fd_ >= 0; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

Fd open_folder(const fs::path& dir) { return Fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)); }

// Makes a folder's entries (renames, links, removals) durable. Filesystems that cannot flush (EINVAL) have
// nothing to flush.
void sync(int fd, const fs::path& dir) {
  if (::fsync(fd) != 0 && errno != EINVAL) fail("cannot flush", dir, errno);
}

void sync(const fs::path& dir) {
  const Fd fd = open_folder(dir);
  if (!fd) fail("cannot open", dir, errno);
  sync(fd.get(), dir);
}

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

enum class Flock { kTaken, kBusy, kUnsupported };

Flock take(int fd, int how) {
  while (::flock(fd, how) != 0) {
    if (errno == EINTR) continue;
    return errno == EWOULDBLOCK ? Flock::kBusy : Flock::kUnsupported;
  }
  return Flock::kTaken;
}

// An exclusive flock() on a folder while it lives. Staging folders are created and cleaned under their
// folder's lock, and OUTDIR is locked while files are put in. A folder swapped away while we waited (by
// another render's exchange) is opened again, so the lock is on what the path names now.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      fd_ = open_folder(dir);
      if (!fd_) return;
      if (take(fd_.get(), LOCK_EX) != Flock::kTaken) return;  // a filesystem without locks on folders
      struct stat held {
      }, now{};
      if (::fstat(fd_.get(), &held) == 0 && ::stat(dir.c_str(), &now) == 0 && same_file(held, now)) {
        locked_ = true;
        return;
      }
    }
    fd_.reset();
  }
  bool open() const { return static_cast<bool>(fd_); }
  bool locked() const { return locked_; }
  int fd() const { return fd_.get(); }

 private:
  Fd fd_;
  bool locked_ = false;
};

bool is_staging_name(std::string_view name) {
  if (name.size() != kPrefix.size() + kIdDigits || name.substr(0, kPrefix.size()) != kPrefix) return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(kPrefix.size()), name.end(),
                     [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string staging_name() {
  thread_local std::random_device device;  // one per thread: renders may run on several
  const std::uint64_t v = (std::uint64_t{device()} << 32) ^ device();
  std::array<char, kIdDigits + 1> digits{};
  std::snprintf(digits.data(), digits.size(), "%016llx", static_cast<unsigned long long>(v));
  return std::string(kPrefix) + digits.data();
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    names.push_back(it->path().filename().string());
  }
  if (ec) fail("cannot list", dir, ec.value());
  std::sort(names.begin(), names.end());
  return names;
}

bool mount_point(const fs::path& dir, const struct stat& st) {
  struct statx sx {};
  if (::statx(AT_FDCWD, dir.c_str(), AT_SYMLINK_NOFOLLOW, 0, &sx) == 0 &&
      (sx.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT) != 0 &&
      (sx.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0) {
    return true;
  }
  struct stat up {};
  return ::stat(dir.parent_path().c_str(), &up) == 0 && up.st_dev != st.st_dev;
}

bool current_folder(const struct stat& st) {
  struct stat here {};
  return ::stat(".", &here) == 0 && same_file(here, st);
}

// OUTDIR made absolute ("out/" names out), with the symlinks of its last part followed: the files go
// where a symlinked OUTDIR points, and the symlink stays.
fs::path resolve(const fs::path& outdir) {
  if (outdir.empty()) throw Error("no output folder given");
  fs::path p = fs::absolute(outdir).lexically_normal();
  if (p.filename().empty() && p != p.root_path()) p = p.parent_path();
  for (int hops = 0;; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) break;
    if (hops == kMaxSymlinks) fail("too many levels of symbolic links at", outdir, 0);
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) fail("cannot read the symbolic link", p, ec.value());
    p = (to.is_absolute() ? to : p.parent_path() / to).lexically_normal();
    if (p.filename().empty() && p != p.root_path()) p = p.parent_path();
  }
  return p;
}

// A folder of the user's where a render file goes is neither replaced (with what it holds) nor can a file be
// renamed over it: refused before the commit point.
void refuse_folders(const fs::path& target, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    struct stat st {};
    if (::lstat((target / n).c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
      throw Error((target / n).string() + " is a folder where the render writes a file");
    }
  }
}

// A dead render's staging folder: removed, after completing its moves when it had passed its commit point
// (roll forward; only a staging folder inside its target has one).
void finish_dead(const fs::path& dir, const fs::path& root) {
  std::error_code ec;
  const fs::path committed = root / "commit";
  if (fs::is_directory(fs::symlink_status(committed, ec))) {
    bool moved = false;
    for (const auto& n : entries(committed)) {
      moved = ::rename((committed / n).c_str(), (dir / n).c_str()) == 0 || moved;
    }
    if (moved) sync(dir);
  }
  fs::remove_all(root, ec);
}

// Removes the staging folders in `dir` whose render is dead: those whose lock can be taken, and, when the
// caller holds dir's lock (staging folders are created under it), those without a lock file.
void clean(const fs::path& dir, bool dir_locked) {
  std::vector<std::string> names;
  try {
    names = entries(dir);
  } catch (const Error&) {
    return;  // cleaning is a courtesy: a folder that cannot be listed is not ours to clean
  }
  for (const auto& n : names) {
    if (!is_staging_name(n)) continue;
    const fs::path root = dir / n;
    struct stat st {};
    if (::lstat(root.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) continue;
    const Fd lock(::open((root / "lock").c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
    if (!lock) {
      if (errno != ENOENT || !dir_locked) continue;
    } else if (take(lock.get(), LOCK_EX | LOCK_NB) != Flock::kTaken) {
      continue;  // alive, or a filesystem that cannot tell
    }
    try {
      finish_dead(dir, root);
    } catch (const Error&) {
      // Left for a later render.
    }
  }
}

}  // namespace

OutputFolder::OutputFolder(const fs::path& outdir) : target_(resolve(outdir)) {
  const bool top = target_ == target_.root_path();
  if (!top) {
    std::error_code ec;
    fs::create_directories(target_.parent_path(), ec);
    if (ec) fail("cannot create", target_.parent_path(), ec.value());
    parent_ = fs::canonical(target_.parent_path(), ec);
    if (ec) fail("cannot resolve", target_.parent_path(), ec.value());
    target_ = parent_ / target_.filename();
  }
  struct stat t {};
  const bool exists = ::lstat(target_.c_str(), &t) == 0;
  if (!exists && errno != ENOENT) fail("cannot inspect", target_, errno);
  if (exists && !S_ISDIR(t.st_mode)) throw Error(target_.string() + " exists and is not a folder");
  inside_ = exists && (top || mount_point(target_, t) || current_folder(t));
  // Parent before target, here and in commit(): one order of locks, so two renders never wait on each other.
  std::optional<FolderLock> parent_lock, target_lock;
  if (!top) {
    parent_lock.emplace(parent_);
    if (parent_lock->open()) clean(parent_, parent_lock->locked());
  }
  if (exists) {
    target_lock.emplace(target_);
    if (target_lock->open()) clean(target_, target_lock->locked());
  }
  if (!inside_) {
    const int err = create_staging(parent_);
    if (err == 0) return;
    // A parent we may not write into, beside a target we may: staged inside.
    if (!exists || (err != EACCES && err != EPERM && err != EROFS))
      fail("cannot create a folder in", parent_, err);
    inside_ = true;
  }
  if (const int err = create_staging(target_); err != 0) fail("cannot create a folder in", target_, err);
}

OutputFolder::~OutputFolder() {
  if (!committed_) discard();
  release();
}

int OutputFolder::create_staging(const fs::path& dir) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    const fs::path root = dir / staging_name();
    if (::mkdir(root.c_str(), 0700) != 0) {
      if (errno == EEXIST) continue;
      return errno;
    }
    // Taken before the caller lets go of dir's lock: no cleaner sees this folder unlocked.
    Fd lock(::open((root / "lock").c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600));
    const int err = lock ? 0 : errno;
    if (lock && take(lock.get(), LOCK_EX | LOCK_NB) == Flock::kBusy) fail("cannot lock", root / "lock", 0);
    if (err != 0 || ::mkdir((root / "new").c_str(), 0777) != 0) {
      const int e = err != 0 ? err : errno;
      std::error_code ec;
      fs::remove_all(root, ec);
      fail("cannot create the staging folder", root, e);
    }
    root_ = root;
    lock_ = lock.release();
    return 0;
  }
  fail("cannot name a staging folder in", dir, EEXIST);
}

void OutputFolder::release() {
  if (lock_ >= 0) ::close(lock_);
  lock_ = -1;
}

void OutputFolder::discard() {
  if (committed_ || root_.empty()) return;
  std::error_code ec;
  fs::remove_all(root_, ec);
  root_.clear();
  release();
}

std::vector<std::string> OutputFolder::commit() {
  std::vector<std::string> names = entries(files());
  // Each file was flushed by its writer; their names in the staging folder now.
  sync(files());
  try {
    if (!inside_) {
      if (create()) return names;
      struct stat t {};
      if (::lstat(target_.c_str(), &t) != 0 || !S_ISDIR(t.st_mode)) {
        throw Error(target_.string() + " exists and is not a folder");
      }
      if (exchange(names)) return names;
      move_inside(names);
    }
    roll_forward(names);
  } catch (...) {
    if (!committed_) discard();
    throw;
  }
  return names;
}

bool OutputFolder::create() {
  // RENAME_NOREPLACE: an OUTDIR made meanwhile is not replaced but gets the exchange.
  int moved = ::renameat2(AT_FDCWD, files().c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE);
  if (moved != 0 && errno == EINVAL) {
    // A filesystem without RENAME_NOREPLACE.
    struct stat t {};
    if (::lstat(target_.c_str(), &t) == 0) return false;
    moved = ::rename(files().c_str(), target_.c_str());
  }
  if (moved != 0) {
    if (errno == EEXIST || errno == ENOTEMPTY) return false;
    fail("cannot move the render to", target_, errno);
  }
  committed_ = true;
  scheme_ = Scheme::kCreate;
  sync(parent_);
  std::error_code ec;
  fs::remove_all(root_, ec);
  release();
  return true;
}

bool OutputFolder::exchange(const std::vector<std::string>& names) {
  const FolderLock target_lock(target_);
  if (!target_lock.open()) return false;
  struct stat t {};
  if (::fstat(target_lock.fd(), &t) != 0 || mount_point(target_, t) || current_folder(t)) return false;
  refuse_folders(target_, names);
  const std::set<std::string> ours(names.begin(), names.end());
  const fs::path fresh = files();
  // OUTDIR's other entries come along as hard links: the same files, untouched.
  std::set<std::string> kept;
  for (const auto& n : entries(target_)) {
    if (ours.count(n) != 0) continue;
    if (::linkat(AT_FDCWD, (target_ / n).c_str(), AT_FDCWD, (fresh / n).c_str(), 0) != 0) return false;
    kept.insert(n);
  }
  // The folder keeps its mode and owner; one we cannot give it is a reason to move the files instead.
  const Fd folder = open_folder(fresh);
  struct stat mine {};
  if (!folder || ::fstat(folder.get(), &mine) != 0 || ::fchmod(folder.get(), t.st_mode & 07777) != 0)
    return false;
  if ((mine.st_uid != t.st_uid || mine.st_gid != t.st_gid) &&
      ::fchown(folder.get(), t.st_uid, t.st_gid) != 0) {
    return false;
  }
  sync(folder.get(), fresh);
  if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) return false;
  committed_ = true;
  scheme_ = Scheme::kExchange;
  sync(parent_);
  // The old folder is at `fresh` now. What appeared in OUTDIR after the listing above goes over too.
  bool moved = false;
  for (const auto& n : entries(fresh)) {
    if (ours.count(n) != 0 || kept.count(n) != 0) continue;
    moved =
        ::renameat2(AT_FDCWD, (fresh / n).c_str(), AT_FDCWD, (target_ / n).c_str(), RENAME_NOREPLACE) == 0 ||
        moved;
  }
  if (moved) sync(target_);
  std::error_code ec;
  fs::remove_all(root_, ec);
  release();
  return true;
}

void OutputFolder::move_inside(const std::vector<std::string>& names) {
  const fs::path outer = root_, outer_files = files();
  Fd outer_lock(std::exchange(lock_, -1));
  root_.clear();
  auto drop_outer = [&] {
    std::error_code ec;
    fs::remove_all(outer, ec);
  };
  try {
    {
      const FolderLock target_lock(target_);
      if (target_lock.open()) clean(target_, target_lock.locked());
      if (const int err = create_staging(target_); err != 0) fail("cannot create a folder in", target_, err);
    }
    for (const auto& n : names) {
      if (::rename((outer_files / n).c_str(), (files() / n).c_str()) != 0)
        fail("cannot move", outer_files / n, errno);
    }
  } catch (...) {
    drop_outer();
    throw;
  }
  drop_outer();
  inside_ = true;
}

void OutputFolder::roll_forward(const std::vector<std::string>& names) {
  const FolderLock target_lock(target_);
  refuse_folders(target_, names);
  const fs::path committed = root_ / "commit";
  if (::rename(files().c_str(), committed.c_str()) != 0) fail("cannot commit", root_, errno);
  committed_ = true;
  scheme_ = Scheme::kRollForward;
  sync(root_);
  for (const auto& n : names) {
    if (::rename((committed / n).c_str(), (target_ / n).c_str()) != 0) {
      const int err = errno;
      throw Error("cannot move " + (committed / n).string() + " into " + target_.string() + ": " +
                  std::strerror(err) + " (the next render into it completes the move)");
    }
  }
  sync(target_);
  std::error_code ec;
  fs::remove_all(root_, ec);
  release();
}

}  // namespace coverbal::render

// A tmpfs mounted for a test: another filesystem to render into. Mounted in a private mount namespace where
// this process may make one, so nothing outside the test process (and the coverbal it starts) sees it.
#pragma once

#include <sched.h>
#include <sys/mount.h>

#include <filesystem>

namespace coverbal::test {

class Tmpfs {
 public:
  explicit Tmpfs(const std::filesystem::path& at) : at_(at) {
    static const bool private_namespace = [] {
      return ::unshare(CLONE_NEWNS) == 0 && ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
    }();
    (void)private_namespace;
    std::filesystem::create_directories(at);
    mounted_ = ::mount("tmpfs", at.c_str(), "tmpfs", 0, "size=64m") == 0;
  }
  Tmpfs(const Tmpfs&) = delete;
  Tmpfs& operator=(const Tmpfs&) = delete;
  ~Tmpfs() {
    if (mounted_) ::umount2(at_.c_str(), MNT_DETACH);
  }
  // False where this process may not mount (not root, or a sandbox without the capability).
  bool mounted() const { return mounted_; }

 private:
  std::filesystem::path at_;
  bool mounted_ = false;
};

}  // namespace coverbal::test

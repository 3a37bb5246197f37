// `coverbal render` at the edges of its output: symlinked, cross-filesystem and long-named OUTDIRs, standard
// input, SIGINT and SIGTERM while files are written, and SIGKILL at random moments of a replacement.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "render/render.h"
#include "run.h"
#include "tmpfs.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Files = std::map<std::string, std::string>;
using namespace std::chrono_literals;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    names.push_back(it->path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> staging_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& n : listing(dir)) {
    if (n.rfind(".coverbal-", 0) == 0) names.push_back(n);
  }
  return names;
}

// The regular files of a folder and their bytes.
Files contents(const fs::path& dir) {
  Files files;
  for (const auto& n : listing(dir)) {
    if (fs::is_regular_file(fs::symlink_status(dir / n))) files[n] = slurp(dir / n);
  }
  return files;
}

std::string example(const std::string& name) {
  return (fs::path(COVERBAL_SOURCE_DIR) / "examples" / (name + ".xml")).string();
}

// coverbal started as a child of this process, with SIGINT and SIGTERM at their defaults whatever this
// process inherited, its output into `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv = {std::string(COVERBAL_BINARY_DIR) + "/coverbal"};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    std::vector<char*> ptrs;
    ptrs.reserve(argv.size() + 1);
    for (auto& a : argv) ptrs.push_back(a.data());
    ptrs.push_back(nullptr);
    ::execv(ptrs[0], ptrs.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

class RenderEdges : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coverbal-render-edges-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    dir_ = fs::canonical(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Renders `input` into `out` (status 0 expected) and returns what it wrote.
  Files render(const std::string& input, const fs::path& out) {
    const auto r = test::run_coverbal("render " + input + " -o " + out.string() + " -q");
    EXPECT_EQ(r.status, 0) << r.out;
    return contents(out);
  }
  fs::path dir_;
};

TEST_F(RenderEdges, IntoSymlinksLongNamesAndFromStandardInput) {
  const Files reference = render(example("figure2"), dir_ / "reference");
  ASSERT_GE(reference.size(), 5u);
  // A symlink to a folder: the files land in the folder, the symlink stays.
  fs::create_directories(dir_ / "real");
  fs::create_symlink("real", dir_ / "link");
  EXPECT_EQ(render(example("figure2"), dir_ / "link"), reference);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(contents(dir_ / "real"), reference);
  // Names of 230 characters and of the filesystem's 255, new and replaced.
  for (const std::size_t length : {230u, 255u}) {
    const fs::path out = dir_ / std::string(length, 'x');
    EXPECT_EQ(render(example("figure2"), out), reference) << length;
    EXPECT_EQ(render(example("figure2"), out), reference) << length;
  }
  // "-" reads the MURML from standard input.
  const auto piped =
      test::run_coverbal("render - -o " + (dir_ / "piped").string() + " -q < " + example("figure2"));
  EXPECT_EQ(piped.status, 0) << piped.out;
  EXPECT_EQ(contents(dir_ / "piped"), reference);
  const auto bad = test::run_coverbal("render - -o " + (dir_ / "bad").string() + " -q < /dev/zero");
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("<stdin>:1:1: error: the input is more than the limit of 4194304 bytes"),
            std::string::npos)
      << bad.out;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
  EXPECT_TRUE(staging_in(dir_).empty());
}

TEST_F(RenderEdges, IntoAMountPointAndASymlinkToAnotherFilesystem) {
  const Files reference = render(example("figure2"), dir_ / "reference");
  const test::Tmpfs tmpfs(dir_ / "mnt");
  if (!tmpfs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
  std::ofstream(dir_ / "mnt" / "keep") << "keep";
  Files expected = reference;
  expected["keep"] = "keep";
  EXPECT_EQ(render(example("figure2"), dir_ / "mnt"), expected);
  EXPECT_EQ(render(example("figure2"), dir_ / "mnt"), expected);
  fs::create_directories(dir_ / "mnt" / "vol");
  fs::create_symlink(dir_ / "mnt" / "vol", dir_ / "volume");
  EXPECT_EQ(render(example("figure2"), dir_ / "volume"), reference);
  EXPECT_EQ(render(example("figure2"), dir_ / "volume"), reference);
  EXPECT_TRUE(fs::is_symlink(dir_ / "volume"));
  EXPECT_TRUE(staging_in(dir_ / "mnt").empty());
  EXPECT_TRUE(staging_in(dir_ / "mnt" / "vol").empty());
  EXPECT_TRUE(staging_in(dir_).empty());
}

// The library: a cancelled render writes nothing and leaves no staging folder, whether it is cancelled while
// recording or between files.
TEST_F(RenderEdges, ACancelledRenderLeavesOutdirAsItWas) {
  const fs::path out = dir_ / "out";
  const Files old = render(example("pointing"), out);
  for (const bool while_writing : {false, true}) {
    render::RenderOptions o;
    o.viewer = false;
    int asked = 0;
    o.cancelled = [&] {
      ++asked;
      if (!while_writing) return asked > 10;
      for (const auto& s : staging_in(dir_)) {
        if (fs::exists(dir_ / s / "new" / "speech.wav")) return true;
      }
      return false;
    };
    const render::RenderResult r = render::render(example("figure2"), out, o);
    EXPECT_TRUE(r.cancelled) << while_writing;
    EXPECT_EQ(r.status, 3);
    EXPECT_NE(r.message.find("cancelled"), std::string::npos) << r.message;
    EXPECT_TRUE(r.files.empty());
    EXPECT_EQ(contents(out), old) << while_writing;
    EXPECT_EQ(listing(dir_), std::vector<std::string>{"out"}) << while_writing;
  }
}

// SIGINT or SIGTERM while the files are written: the staging folder is removed, OUTDIR is as it was, and the
// process dies of the signal (as the shell expects). The render is stopped once its first file is staged and
// before its fourth is, so that a check for the signal lies ahead of it for certain.
class RenderSignal : public RenderEdges, public ::testing::WithParamInterface<int> {};

TEST_P(RenderSignal, WhileFilesAreWrittenRemovesTheStagingAndDiesOfIt) {
  const int signal = GetParam();
  const fs::path out = dir_ / "out";
  bool tried = false;
  for (int attempt = 0; attempt < 5 && !tried; ++attempt) {
    const Files old = render(example("pointing"), out);
    const pid_t pid =
        spawn({"render", example("figure2"), "-o", out.string(), "--fps", "240", "-q"}, dir_ / "log");
    bool stopped = false;
    const auto give_up = Clock::now() + 60s;
    while (!stopped && Clock::now() < give_up) {
      for (const auto& s : staging_in(dir_)) {
        if (fs::exists(dir_ / s / "new" / "speech.wav")) {
          ::kill(pid, SIGSTOP);
          stopped = true;
          tried = !fs::exists(dir_ / s / "new" / "timeline.json");
        }
      }
      int status = 0;
      if (!stopped && ::waitpid(pid, &status, WNOHANG) == pid) break;  // finished before it could be caught
      std::this_thread::sleep_for(100us);
    }
    if (!stopped) continue;
    if (tried) ::kill(pid, signal);
    ::kill(pid, SIGCONT);
    const int status = wait_for(pid);
    if (!tried) continue;  // too late to stop it for certain: again
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal)
        << "status " << status << ": " << slurp(dir_ / "log");
    EXPECT_EQ(contents(out), old);
    EXPECT_EQ(listing(dir_), (std::vector<std::string>{"log", "out"}));
    EXPECT_TRUE(staging_in(out).empty());
  }
  EXPECT_TRUE(tried) << "never caught the render while it wrote its files";
}

INSTANTIATE_TEST_SUITE_P(Signals, RenderSignal, ::testing::Values(SIGINT, SIGTERM), [](const auto& info) {
  return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM");
});

// Moments to kill a render at, seeded. A machine shared with others makes a render's duration vary twice
// over from one run to the next, so most moments are taken from the render's own progress as seen from
// outside: a fifth after its start (anywhere in its usual lifetime), three fifths after its staging folder
// appears (while its files are written and put in, and a little past), and a fifth after OUTDIR's first file
// changes (its commit: what follows is the removal of the old files and the exit).
struct Moment {
  enum class After { kStart, kStaging, kCommit } after;
  std::chrono::duration<double> delay;
};

class Moments {
 public:
  using Seconds = std::chrono::duration<double>;
  Moments(Seconds staged, Seconds committed, Seconds end)
      : staged_(staged.count()), committed_(committed.count()), end_(end.count()) {}
  Moment next() {
    const double u = uniform(0, 1);
    if (u < 0.2) return {Moment::After::kStart, Seconds(uniform(0, end_))};
    if (u < 0.8) return {Moment::After::kStaging, Seconds(uniform(0, 1.1 * (end_ - staged_)))};
    return {Moment::After::kCommit, Seconds(uniform(0, end_ - committed_))};
  }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double staged_, committed_, end_;
  std::mt19937 rng_{20040610};
};

ino_t inode(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

// Three replacements of `out` (holding a render of inputs[0]) by renders of the inputs in turn, timed: when
// the staging folder appears beside `out`, when the first file in `out` is replaced (the commit: the folder
// swapped, or the first file moved), and when the render ends; the medians.
Moments measure(const std::vector<std::string>& inputs, const fs::path& out) {
  using Seconds = std::chrono::duration<double>;
  std::vector<double> staged, committed, ended;
  for (int k = 0; k < 3; ++k) {
    const ino_t before = inode(out / "animation.bvh");
    const auto start = Clock::now();
    const pid_t pid = spawn({"render", inputs[(k + 1) % 2], "-o", out.string(), "-q"}, "/dev/null");
    Seconds stage{0}, commit{0};
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) != pid) {
      if (stage.count() == 0 && !staging_in(out.parent_path()).empty()) stage = Clock::now() - start;
      if (commit.count() == 0 && inode(out / "animation.bvh") != before) commit = Clock::now() - start;
      std::this_thread::sleep_for(100us);
    }
    const Seconds end = Clock::now() - start;
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    staged.push_back(stage.count() > 0 ? stage.count() : end.count() / 2);
    committed.push_back(commit.count() > 0 ? commit.count() : end.count());
    ended.push_back(end.count());
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return Seconds(v[v.size() / 2]);
  };
  const Moments m(median(staged), median(committed), median(ended));
  std::cout << "a replacing render takes " << median(ended).count() << " s: staging from "
            << median(staged).count() << " s, committed at " << median(committed).count()
            << " s (medians of 3)\n";
  return m;
}

// Kills a render of `input` into `out` with SIGKILL at `moment` (unless it ended before).
void kill_render(const std::string& input, const fs::path& out, const Moment& moment) {
  const ino_t before = inode(out / "animation.bvh");
  auto from = Clock::now();
  const pid_t pid = spawn({"render", input, "-o", out.string(), "-q"}, "/dev/null");
  auto seen = [&] {
    return moment.after == Moment::After::kStaging ? !staging_in(out.parent_path()).empty()
                                                   : inode(out / "animation.bvh") != before;
  };
  if (moment.after != Moment::After::kStart) {
    int status = 0;
    while (!seen()) {
      if (::waitpid(pid, &status, WNOHANG) == pid) return;
      std::this_thread::sleep_for(50us);
    }
    from = Clock::now();
  }
  std::this_thread::sleep_until(from + std::chrono::duration_cast<Clock::duration>(moment.delay));
  ::kill(pid, SIGKILL);
  wait_for(pid);
}

// Replacing an existing OUTDIR is crash-consistent: after a SIGKILL at any moment it holds exactly the old
// set of render files or exactly the new one (byte for byte as reference renders), its other files kept, and
// nothing partial. Each round renders the other input into it, so that every kill interrupts a replacement.
TEST_F(RenderEdges, SigkillAtFiftyMomentsLeavesTheOldOrTheNewCompleteSet) {
  const std::vector<std::string> inputs = {example("figure2"), example("pointing")};
  const std::vector<Files> sets = {render(inputs[0], dir_ / "a"), render(inputs[1], dir_ / "b")};
  ASSERT_NE(sets[0], sets[1]);
  const fs::path parent = dir_ / "p", out = parent / "out";
  render(inputs[0], out);
  Moments moments = measure(inputs, out);  // ends holding inputs[1]'s set
  render(inputs[0], out);
  std::ofstream(out / "notes.txt") << "mine";
  int held = 0, old_count = 0, new_count = 0;
  for (int round = 0; round < 50; ++round) {
    const int next = 1 - held;
    kill_render(inputs[next], out, moments.next());
    Files now = contents(out);
    ASSERT_EQ(now["notes.txt"], "mine") << "round " << round;
    now.erase("notes.txt");
    std::vector<std::string> names;
    for (const auto& [n, bytes] : now) names.push_back(n);
    names.push_back("notes.txt");
    std::sort(names.begin(), names.end());
    ASSERT_EQ(listing(out), names) << "round " << round << ": only files, nothing half-made";
    if (now == sets[held]) {
      ++old_count;
    } else {
      ASSERT_EQ(now, sets[next]) << "round " << round << ": neither the old set nor the new one";
      ++new_count;
      held = next;
    }
  }
  std::cout << "SIGKILL at 50 moments: " << old_count << " ended with the old set, " << new_count
            << " with the new set\n";
  // The next render cleans what the killed ones left and succeeds.
  Files expected = render(inputs[1 - held], out);
  EXPECT_EQ(expected["notes.txt"], "mine");
  expected.erase("notes.txt");
  EXPECT_EQ(expected, sets[1 - held]);
  EXPECT_EQ(listing(parent), std::vector<std::string>{"out"});
  EXPECT_TRUE(staging_in(out).empty());
}

// Where the folder cannot be exchanged (here: it holds a sub-folder), a kill may leave a mix of two renders'
// files but never a partial file, and the next render completes the interrupted moves first.
TEST_F(RenderEdges, SigkillDuringARollForwardIsCompletedByTheNextRender) {
  const std::vector<std::string> inputs = {example("figure2"), example("pointing")};
  const std::vector<Files> sets = {render(inputs[0], dir_ / "a"), render(inputs[1], dir_ / "b")};
  const fs::path out = dir_ / "out";
  render(inputs[0], out);
  fs::create_directories(out / "sub");
  Moments moments = measure(inputs, out);
  render(inputs[0], out);
  int held = 0, mixed = 0;
  for (int round = 0; round < 20; ++round) {
    const int next = 1 - held;
    kill_render(inputs[next], out, moments.next());
    // Every render file whole, from one set or the other.
    for (const auto& [n, bytes] : contents(out)) {
      const bool whole = (sets[0].count(n) != 0 && sets[0].at(n) == bytes) ||
                         (sets[1].count(n) != 0 && sets[1].at(n) == bytes);
      ASSERT_TRUE(whole) << "round " << round << ": " << n;
    }
    if (contents(out) != sets[0] && contents(out) != sets[1]) ++mixed;
    // The next render's first step (its OutputFolder) completes a committed render's moves; taken alone here,
    // so that what OUTDIR then holds is the killed render's doing.
    { const render::OutputFolder next_render(out); }
    const Files now = contents(out);
    if (now == sets[next]) {
      held = next;
    } else {
      ASSERT_EQ(now, sets[held]) << "round " << round << ": neither complete set after the next render";
    }
    ASSERT_EQ(listing(out).size(), now.size() + 1) << "round " << round << ": only the files and sub";
  }
  std::cout << "SIGKILL during roll-forward: " << mixed
            << " of 20 left a mix that the next render completed\n";
}

}  // namespace
}  // namespace coverbal

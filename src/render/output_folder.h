// OUTDIR of `coverbal render`: the new files are written into a staging folder on OUTDIR's own filesystem
// and put in by one step that a crash cannot split, so OUTDIR holds the old set of render files or the new
// one, never a partial file (and never a mix, except for a moment under the roll-forward scheme below, which
// the next render completes). Entries of OUTDIR that the render does not write are kept.
//
// Where the staging folder is: OUTDIR's real target is found first (a symlinked OUTDIR stays a symlink).
// The staging folder goes beside that target, `.coverbal-` and 16 hex digits (fixed length, so OUTDIR's
// name may be as long as the filesystem allows); when the target is a mount point, or is the current
// folder (a shell sitting in it would be left in the removed old folder), it goes inside the target. Either
// way it is on the target's filesystem: renames never cross devices.
//
// How the files are put in (commit):
// - OUTDIR missing: the staging folder becomes OUTDIR by one rename.
// - Exchange (the usual case): the staging folder gets hard links of OUTDIR's other entries and takes
//   OUTDIR's mode and owner; renameat2(RENAME_EXCHANGE) swaps the two folders at once; the old folder is
//   then removed (entries that appeared in OUTDIR meanwhile are moved over first).
// - Roll forward (where the exchange cannot work: a mount point, a filesystem without RENAME_EXCHANGE,
//   entries that cannot be hard-linked such as sub-folders, an owner that cannot be kept): the staging
//   folder is inside OUTDIR; renaming its `new` folder to `commit` is the commit point, then its files are
//   renamed into OUTDIR one by one. A crash between those renames leaves OUTDIR with a mix and the committed
//   staging folder: the next render into OUTDIR finishes the moves (rolls forward) before anything else.
// Files and folders are fsynced before and after each of these steps, so the same holds after a power cut.
//
// Stale staging folders: each holds a `lock` file that its render keeps flock()ed while it lives (a lock
// dies with its process, so a reused PID cannot fake a live one). Every render first removes (or rolls
// forward) the staging folders beside and inside its target whose lock it can take. A staging folder and its
// lock are created while the render holds a lock on the folder they are in, and cleaners hold that lock too,
// so a cleaner never sees a live render's staging folder before its lock is taken.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace coverbal::render {

class OutputFolder {
 public:
  enum class Scheme { kNone, kCreate, kExchange, kRollForward };

  // Resolves `outdir`, creates the folders above it, cleans stale staging folders and creates this render's
  // staging folder, locked. Throws coverbal::Error; OUTDIR's files are unchanged then (the folders above it
  // may have been created, and stale staging folders removed).
  explicit OutputFolder(const std::filesystem::path& outdir);
  // Removes the staging folder unless commit() passed its commit point.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // OUTDIR's real target (absolute, symlinks of its last part followed).
  const std::filesystem::path& target() const { return target_; }
  // The folder to write the new files into.
  std::filesystem::path files() const { return root_ / "new"; }
  // The staging folder (holding `lock` and the new files).
  const std::filesystem::path& staging() const { return root_; }

  // Puts the staged files into the target (see above) and returns their names, sorted. Throws
  // coverbal::Error; before the commit point the target is then unchanged and the staging folder is removed.
  std::vector<std::string> commit();
  // The scheme commit() used (kNone before).
  Scheme scheme() const { return scheme_; }
  // Removes the staging folder now (before commit).
  void discard();

 private:
  // Creates and locks a staging folder in `dir` (the caller holds dir's lock); returns mkdir's errno.
  int create_staging(const std::filesystem::path& dir);
  bool create();
  void roll_forward(const std::vector<std::string>& names);
  bool exchange(const std::vector<std::string>& names);
  void move_inside(const std::vector<std::string>& names);
  void release();

  std::filesystem::path target_;
  std::filesystem::path parent_;
  bool inside_ = false;  // the staging folder is inside the target
  std::filesystem::path root_;
  int lock_ = -1;
  bool committed_ = false;
  Scheme scheme_ = Scheme::kNone;
};

}  // namespace coverbal::render

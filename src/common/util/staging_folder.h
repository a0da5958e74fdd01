// One folder's hidden staging area for a result set: FOLDER/.rastray.tmp-XXXXXX/ holding new/ (the files
// to move in, under their final names) and old/ (links to the files they replace, to put them back if
// the move fails). The area is locked (flock) for as long as the run that made it lives: a later run
// removes the areas whose lock it can take, i.e. those of runs that were killed (SIGKILL, power loss).
#pragma once
#include <filesystem>
#include <string>

namespace rastray {

inline constexpr const char* kStagingPrefix = ".rastray.tmp-";
// A staging area whose files are being moved into place is renamed to this first: if the run is killed
// then, the next run finishes the move (every file in new/ is complete) instead of removing them.
inline constexpr const char* kCommittingPrefix = ".rastray.commit-";

class StagingFolder {
 public:
  // Sweeps stale areas in `folder`, then makes and locks a fresh one. `target` names the file that asked
  // for it, for messages. A folder that is missing or cannot be written is an InputError.
  StagingFolder(const std::filesystem::path& folder, const std::filesystem::path& target);
  ~StagingFolder();  // removes the area and everything left in it
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& folder() const { return folder_; }
  const std::filesystem::path& area() const { return area_; }
  int folder_fd() const { return folder_fd_; }
  int new_fd() const { return new_fd_; }
  int old_fd() const { return old_fd_; }
  // Renames the area to kCommittingPrefix + its suffix, with `stale` (names the commit removes, one a
  // line) written in it first.
  void mark_committing(const std::string& stale);

 private:
  void create(const std::filesystem::path& target);
  void release();
  std::filesystem::path folder_, area_;
  int folder_fd_ = -1, area_fd_ = -1, new_fd_ = -1, old_fd_ = -1;
};

// Removes the staging areas of dead runs in `folder` (and the per-file temporaries `.NAME.tmp-PID-HEX`
// of earlier rastray versions whose process is gone), and finishes the commits they were killed in.
// Live runs' areas are locked and left alone.
void sweep_stale_staging(const std::filesystem::path& folder);

}  // namespace rastray

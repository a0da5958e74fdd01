// What a run does with the staging areas it finds in a folder before it stages its own there
// (docs/robustness.md, "What the next run recovers, and what it leaves alone"). A run killed by SIGKILL or a
// power cut leaves its area behind: one still staging is removed; one killed inside its commit (renamed to
// .rastray.commit-TOKEN) holds the new files not moved in yet, and those are moved in, completing the set.
//
// Both happen only to an area the run can prove its own (staging_manifest.h): a folder, not a link, named
// with a 128-bit token, owned by this user, unlocked (its run is gone), whose manifest names the same token,
// user, area inode and folder inode; for a commit, every file in new/ listed, each still of the size, inode
// and checksum it was staged with, and none of the targets a folder or one of this run's inputs. Anything
// else is left exactly as it is, with one warning line. Nothing outside the area is ever deleted: the files
// the killed commit was to remove stay until the next run of that command (output_set.h), and only files
// the manifest lists are renamed, only into the area's own folder.
#pragma once
#include <filesystem>
#include <vector>

#include "common/util/staging_manifest.h"

namespace rastray {

// Sweeps the folder `folder`, open as `folder_fd`; `inputs` are the identities of the run's input files.
// Live runs' areas (locked) are left alone without a word.
void sweep_stale_staging(const std::filesystem::path& folder, int folder_fd, const std::vector<FileId>& inputs);

}  // namespace rastray

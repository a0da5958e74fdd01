// A command's result set, written all or nothing. Every file is first written in full to a hidden
// staging area beside its target (StagingFolder); commit() then moves them all into place with renames,
// the termination signals held, and puts back what it replaced if a rename fails. Until commit() the
// old files are untouched; a set that is abandoned (an error, a full disk, Ctrl-C) removes its staging
// areas and leaves the old set as it was. See docs/robustness.md for the guarantee and its one window.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/util/held_signals.h"
#include "common/util/staging_folder.h"

namespace rastray {

// For a folder of outputs: a hidden file in it that lists the set's files, and which names the command
// writes there. The next set written with the same manifest removes the files of this one it does not write
// again, and no other file: only names `ours` accepts, never a folder, never one of the run's inputs.
struct SetManifest {
  std::filesystem::path file;  // empty: no manifest (the set's files are all the set has)
  std::function<bool(const std::string&)> ours;
};

class OutputSet {
 public:
  // `inputs`: the run's input files. No file of the set, no file it removes and no file a recovered staging
  // area of a killed run would move in may be one of them (the CLI refuses such outputs before it renders;
  // this is the last guard, and the one that covers the recovery).
  explicit OutputSet(const std::vector<std::string>& inputs = {}, SetManifest manifest = {});
  ~OutputSet();  // an uncommitted set removes what it staged; held signals are delivered after that
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Makes a missing output folder now (its parent must exist) and removes it again if the set is abandoned.
  void create_folder(const std::filesystem::path& dir);
  // Writes the new content of `target` to the staging area (flushed to disk). Throws Interrupted when a
  // termination signal is pending, InputError for a bad path, std::runtime_error when writing fails.
  void add(const std::filesystem::path& target, const void* data, size_t size);
  void add(const std::filesystem::path& target, const std::string& text) { add(target, text.data(), text.size()); }
  void add(const std::filesystem::path& target, const std::vector<uint8_t>& bytes) {
    add(target, bytes.data(), bytes.size());
  }
  // For a program that writes a file itself (gnuplot): where it should write target's new content, and
  // adopt(target) once it has.
  std::filesystem::path stage_path(const std::filesystem::path& target);
  void adopt(const std::filesystem::path& target);
  // A scratch file in the staging area of `folder` (a script, a log), removed with it.
  std::filesystem::path scratch_path(const std::filesystem::path& folder, const std::string& name);
  // Moves every staged file into place. On failure (an error is thrown) the old files are back.
  void commit();

 private:
  struct Member {
    StagingFolder* stage;
    std::string name;
    std::filesystem::path target;
    uint64_t hash = 0;  // of the staged bytes, for the commit's manifest
  };
  StagingFolder& stage_for(const std::filesystem::path& target);
  Member& member_for(const std::filesystem::path& target);
  bool is_input(int folder_fd, const std::string& name) const;
  std::vector<std::string> stale_names();
  std::string manifest_list() const;
  bool add_manifest(const std::vector<std::string>& stale);
  void rewrite_manifest() const;
  std::vector<bool> existing_targets() const;
  std::vector<bool> keep_old_files(const std::vector<bool>& existed) const;
  void mark_committing() const;
  void move_in(const std::vector<bool>& existed, const std::vector<bool>& kept) const;

  HeldSignals hold_;  // first: released last, after the staging areas are gone
  std::vector<FileId> inputs_;
  SetManifest manifest_;
  std::vector<std::unique_ptr<StagingFolder>> stages_;
  std::vector<Member> members_;
  std::vector<std::filesystem::path> created_folders_;
  bool committed_ = false;
};

}  // namespace rastray

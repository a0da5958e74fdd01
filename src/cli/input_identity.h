// Refusing an output that would overwrite one of the run's inputs. Files are compared by identity (device
// and inode, after following symbolic links), so a hard link, a symbolic link or another spelling of the
// same path ("./a.png", "dir/../a.png") is caught as well as the same name. Checked before anything is
// rendered or written.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rastray::cli {

// The files a run reads: those named on the command line, and a loaded scene's Scene::input_files.
using InputFiles = std::vector<std::string>;

// True when both paths exist and are the same file.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws InputError "OPTION OUTPUT: is the input INPUT (it would be overwritten)" when `output` is one of
// `inputs`. An empty output (the option not given) is never refused.
void refuse_output_onto_input(const std::string& option, const std::string& output, const InputFiles& inputs);

// The same for the files in the output folder `dir` whose names `written` says the run writes (or
// removes): "OPTION DIR: DIR/NAME is the input INPUT (it would be overwritten)".
void refuse_folder_onto_input(const std::string& option, const std::string& dir,
                              const std::function<bool(const std::string&)>& written, const InputFiles& inputs);
// The folder's files named in `names`.
void refuse_folder_onto_input(const std::string& option, const std::string& dir, const std::vector<std::string>& names,
                              const InputFiles& inputs);

}  // namespace rastray::cli

// The lessons: prepared states of the viewer, one per part of the lecture, read from the JSON files of a
// folder (assets/lessons/, docs/lessons.md). Files are taken in the order of their names (01_..., 02_...).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/shading/render_options.h"
#include "viewer/viewer.h"

namespace rastray::cli {

// One lesson file; `shared` are the command line's options, under the lesson's own. Throws InputError
// naming the file and the field.
viewer::Lesson read_lesson(const std::filesystem::path& file, const std::filesystem::path& scenes,
                           const RenderOptions& shared);
// A lesson file that could not be read: its name (as --lesson takes it) and the one-line error.
struct LessonProblem {
  std::string name, error;
};
// Every *.json of `folder`, in name order; a file that cannot be read is left out and said in `problems`
// (one bad file of an instructor's must not keep the viewer from opening).
std::vector<viewer::Lesson> read_lessons(const std::filesystem::path& folder, const std::filesystem::path& scenes,
                                         const RenderOptions& shared, std::vector<LessonProblem>& problems);
// The name --lesson takes for a lesson file: its name without the leading number and .json.
std::string lesson_name(const std::filesystem::path& file);
// The folder of the lessons that come with rastray, and of its scenes.
std::filesystem::path lessons_folder();
std::filesystem::path scenes_folder();

}  // namespace rastray::cli

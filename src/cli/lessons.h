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
// Every *.json of `folder`, in name order.
std::vector<viewer::Lesson> read_lessons(const std::filesystem::path& folder, const std::filesystem::path& scenes,
                                         const RenderOptions& shared);
// The folder of the lessons that come with rastray, and of its scenes.
std::filesystem::path lessons_folder();
std::filesystem::path scenes_folder();

}  // namespace rastray::cli

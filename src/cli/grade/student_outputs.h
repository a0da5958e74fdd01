// What a student's program writes into its output folder, read and checked against the exported scene's
// image size (docs/grading.md, "What a student's program writes"). Every file but image.png is optional.
// A file that is there but wrong (another size, not a PNG, an id out of range) is refused with one line
// naming it: the grade never guesses at what a broken file meant.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/image/image8.h"
#include "common/step/student_trace.h"

namespace rastray::cli::grade {

// The student's trace is read by common/step/student_trace.h (step and the viewer replay it too).
using rastray::TraceEvent;

struct StudentOutputs {
  Image8 image;  // image.png, sRGB
  std::optional<std::vector<uint32_t>> prim;  // prim.png or prim.pfm; 0xFFFFFFFF where nothing is hit
  std::optional<std::vector<float>> depth;  // depth.pfm, eye depth, +inf where nothing is hit
  std::optional<std::vector<uint8_t>> shadow;  // shadow.png: per pixel, bit l set where light l is blocked
  std::vector<TraceEvent> trace;  // trace.jsonl (empty when absent)
  bool has_trace = false;
  std::vector<std::string> files;  // the files read, in the order above
};

// The id a prim.png colour stands for: (r << 16 | g << 8 | b) - 1, black for nothing.
uint32_t id_of_colour(uint8_t r, uint8_t g, uint8_t b);

// Reads `dir`'s outputs for a width x height image; throws InputError naming the file and what was expected.
// A PNG's header is checked against the size before anything is decoded (a claimed 10^9 pixels costs nothing).
StudentOutputs read_student_outputs(const std::filesystem::path& dir, int width, int height, uint32_t primitives);

using rastray::read_trace;

}  // namespace rastray::cli::grade

// What parsing a JSON scene costs in memory, counted on its text before nlohmann::json parses it: the document
// (DOM) takes a multiple of the text, up to about 30 times for arrays of small numbers, so the 256 MiB file limit
// alone does not bound it (common/util/memory_budget.h; docs/robustness.md, "Limits").
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "common/util/memory_budget.h"

namespace rastray {

// The JSON's parts, counted outside strings; a malformed text is counted as far as it goes (the parser then says
// where it is wrong).
struct JsonCounts {
  uint64_t values = 0;  // at most: the root, every array element, every member's value
  uint64_t arrays = 0, objects = 0, members = 0;
  uint64_t strings = 0, string_bytes = 0;  // keys included
};
JsonCounts count_json(std::string_view text);

// An upper bound on the bytes of nlohmann::json's document of such a text (vectors at up to twice their size, as
// growth by doubling leaves them, and the allocator's 16 bytes a block), and of the scene's vertex arrays a
// value can become. The text itself is not included.
uint64_t json_document_bytes(const JsonCounts& counts);

// Refuses `text` (a copy of the file's `file_bytes`) before it is parsed when its document would pass `budget`,
// naming `origin`; returns the budget holding the document and both texts, for what is read while it lives.
MemoryBudget check_json_memory(uint64_t file_bytes, std::string_view text, const std::string& origin,
                               const MemoryBudget& budget);

// A procedural shape's bytes per triangle while it is made and joins the scene: MeshData's double vertices and
// indices, the scene's float ones, at up to twice their size (measured: 4193408 triangles of a grid, 331 MB peak).
inline constexpr uint64_t kShapeBytesPerTriangle = 128;

}  // namespace rastray

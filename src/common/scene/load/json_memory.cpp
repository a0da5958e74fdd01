#include "common/scene/load/json_memory.h"

#include "common/util/memory_budget.h"

namespace rastray {

JsonCounts count_json(std::string_view text) {
  JsonCounts c;
  c.values = 1;  // the root
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_string) {
      if (ch == '\\')
        ++i;  // an escape: the next byte is not the end of the string
      else if (ch == '"')
        in_string = false;
      else
        ++c.string_bytes;
      continue;
    }
    switch (ch) {
      case '"':
        in_string = true, ++c.strings;
        break;
      case '[':
        ++c.arrays, ++c.values;
        break;  // its first element, if any
      case '{':
        ++c.objects;
        break;
      case ',':
        ++c.values;
        break;  // the next element (or member: counted twice, an upper bound)
      case ':':
        ++c.members, ++c.values;
        break;
      default:
        break;
    }
  }
  return c;
}

uint64_t json_document_bytes(const JsonCounts& c) {
  // A value is 16 bytes in its array's or member's storage: 32 with the array's spare capacity. As a number of a
  // mesh it becomes at most a double of MeshData and a float of the scene, at up to twice their size: 24 more.
  const uint64_t values = bytes_times(c.values, 32 + 24);
  // An array is a std::vector on the heap (24 bytes, a 32-byte block) and its storage's block header; an object a
  // std::map (48, 64), each member a tree node of 80 bytes (a 96-byte block) with its key's std::string in it.
  const uint64_t containers = bytes_times(c.arrays, 32 + 16) + bytes_times(c.objects, 64);
  const uint64_t members = bytes_times(c.members, 96);
  // A string value is a std::string on the heap (32 bytes, 48); a long one (and a long key) adds its characters.
  const uint64_t strings = bytes_plus(bytes_times(c.strings, 48), bytes_times(c.string_bytes, 2));
  return bytes_plus(bytes_plus(values, containers), bytes_plus(members, strings));
}

MemoryBudget check_json_memory(uint64_t file_bytes, std::string_view text, const std::string& origin,
                               const MemoryBudget& budget) {
  const JsonCounts counts = count_json(text);
  const uint64_t document = json_document_bytes(counts), texts = bytes_plus(file_bytes, text.size());
  budget.check(document, origin, "to parse (" + std::to_string(counts.values) + " JSON values)", texts);
  return budget.holding(bytes_plus(document, texts));
}

}  // namespace rastray

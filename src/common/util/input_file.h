// Reading a user's input file whole, refusing what would hang or exhaust memory (folders, devices,
// FIFOs, files larger than a stated limit), with errors that name the file and say what was wrong.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace rastray {

// The whole of a regular file. `kind` names what was expected ("an OBJ mesh") in errors; a file
// larger than max_bytes is refused before reading, and one that is not a regular file before it is opened.
// Throws InputError.
std::string read_input_file(const std::filesystem::path& path, const std::string& kind, uint64_t max_bytes);

// Why an optional companion file (a .mtl, a texture) is simply not there for us: "no such file" or
// "cannot be read (Permission denied)". nullopt when it exists and can be opened, and also when it
// exists but is the wrong kind of thing (a folder, a device): read_input_file then says so as an error.
std::optional<std::string> missing_or_unreadable(const std::filesystem::path& path);

// "12.3 MiB", for limits in messages.
std::string byte_size_text(uint64_t bytes);

}  // namespace rastray

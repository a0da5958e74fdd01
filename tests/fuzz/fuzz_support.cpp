#include "fuzz_support.h"

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace rastray::fuzz {

namespace {
std::filesystem::path make_scratch_dir() {
  // Every execution writes its input to a file: a RAM-backed folder makes that several times faster.
  const char* tmp = std::getenv("TMPDIR");
  std::string base = tmp && *tmp ? tmp : std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
  std::string pattern = base + "/rastray-fuzz-XXXXXX";
  if (!::mkdtemp(pattern.data())) invariant_failed("cannot create a scratch folder in " + base);
  return pattern;
}

// Never destroyed, so the exit handler below can still read it after static destructors ran.
const std::filesystem::path* const g_scratch = new std::filesystem::path(make_scratch_dir());

void remove_scratch_dir() {
  std::error_code ignored;
  std::filesystem::remove_all(*g_scratch, ignored);
}
}  // namespace

const std::filesystem::path& scratch_dir() {
  // One folder for the whole fuzzing process (libFuzzer calls the target millions of times), removed
  // at a normal exit; after a crash it stays, with the inputs that were being read.
  static const bool registered = std::atexit(remove_scratch_dir) == 0;
  (void)registered;
  return *g_scratch;
}

void write_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) invariant_failed("cannot write " + path.string());
}

std::vector<std::string_view> split(const uint8_t* data, size_t size, std::string_view separator, size_t max_parts) {
  std::string_view all(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < max_parts) {
    size_t at = all.find(separator);
    if (at == std::string_view::npos) break;
    parts.push_back(all.substr(0, at));
    all.remove_prefix(at + separator.size());
  }
  parts.push_back(all);
  return parts;
}

void invariant_failed(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant failed: %s\n", what.c_str());
  std::abort();
}

}  // namespace rastray::fuzz

// rastray-import: the child process in which rastray runs the third-party parsers (Assimp for meshes,
// stb_image for images), so that a crash, an abort, a hang or a blow-up in them ends this process and not
// rastray (common/util/sandboxed_child.h). Started by rastray only:
//
//   rastray-import mesh PATH materials|no-materials TEXTURE_BYTES_USED   (mesh_reply.h)
//   rastray-import image PATH CHANNELS                                   (image_decoder.h)
//
// The limits come first, before any input is read; the reply goes to standard output in the format of
// reply_format.h, and nothing else does (standard output is moved aside, so a library that prints cannot
// corrupt the reply). An allocation that fails ends the process with kChildOutOfMemoryExit.
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "common/image/image_decoder.h"
#include "common/scene/load/texture_file.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/reply_format.h"
#include "common/util/sandboxed_child.h"
#include "import/assimp_mesh.h"

#if defined(RASTRAY_ASAN)
// Assimp 5.2 leaks the mesh it was building when a loader throws (scripts/lsan-suppressions.txt).
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\n"; }
#endif

namespace {

using namespace rastray;

[[noreturn]] void out_of_memory() { std::_Exit(kChildOutOfMemoryExit); }

void decode_image(int reply, const std::string& path, int channels) {
  std::string bytes = read_input_file(path, "an image", 1ull << 30);
  write_image_reply(reply, decode_image_here(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), channels));
}

int run(int reply, int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "mesh" && argc == 5) {
      uint64_t used = std::strtoull(argv[4], nullptr, 10);
      write_mesh_reply(reply, import_assimp_mesh(argv[2], std::string(argv[3]) == "materials", used));
      return 0;
    }
    if (mode == "image" && argc == 4) {
      int channels = std::atoi(argv[3]);
      if (channels != 3 && channels != 4) return 64;
      decode_image(reply, argv[2], channels);
      return 0;
    }
  } catch (const InputError& e) {
    write_text_reply(reply, ReplyKind::InputError, e.what());
    return 0;
  } catch (const std::bad_alloc&) {
    out_of_memory();
  }
  std::fprintf(stderr, "rastray-import: started by rastray only (usage in src/import/main.cpp)\n");
  return 64;
}

}  // namespace

int main(int argc, char** argv) {
  rastray::apply_child_limits();
  std::set_new_handler(out_of_memory);
  int reply = ::dup(1);  // the pipe; standard output then goes where standard error goes
  if (reply < 0 || ::dup2(2, 1) < 0) return 70;
  int status = run(reply, argc, argv);
  std::fflush(nullptr);
  // _exit: no destructors or exit handlers run after the reply (a library's broken state cannot turn a
  // complete reply into a crash), and under AddressSanitizer no leak check of Assimp's error paths.
  ::_exit(status);
}

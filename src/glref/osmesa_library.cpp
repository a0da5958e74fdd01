#include "glref/osmesa_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace rastray::glref {

namespace {
template <class F>
void look_up(void* library, const char* name, F& out) {
  out = reinterpret_cast<F>(dlsym(library, name));
  if (!out) throw std::runtime_error(std::string("gl: libOSMesa has no ") + name);
}
}  // namespace

OsMesaLibrary open_osmesa() {
  // RTLD_LOCAL: its gl* symbols stay out of the process's namespace (the viewer's window has libGL's).
  void* library = nullptr;
  std::string tried;
  for (const char* name : {RASTRAY_OSMESA_LIBRARY, "libOSMesa.so.8", "libOSMesa.so"}) {
    library = dlopen(name, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (library) break;
    tried += std::string(tried.empty() ? "" : "; ") + dlerror();
  }
  if (!library) throw std::runtime_error("gl: cannot open Mesa's libOSMesa (" + tried + ")");
  OsMesaLibrary lib;
  look_up(library, "OSMesaCreateContextExt", lib.CreateContextExt);
  look_up(library, "OSMesaMakeCurrent", lib.MakeCurrent);
  look_up(library, "OSMesaDestroyContext", lib.DestroyContext);
  look_up(library, "OSMesaGetProcAddress", lib.GetProcAddress);
  return lib;
}

}  // namespace rastray::glref

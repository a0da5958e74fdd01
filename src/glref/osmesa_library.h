// Mesa's OSMesa, opened when a GL context is first made rather than linked: libOSMesa brings LLVM (for
// llvmpipe), whose relocations alone put about 45 MB into every rastray process at start-up, and most runs
// (a raster or raytrace render, compare without --gl, bench without the gl row) never draw with it.
#pragma once
#include <GL/osmesa.h>

namespace rastray::glref {

// The four OSMesa entry points the offscreen context uses.
struct OsMesaLibrary {
  decltype(&OSMesaCreateContextExt) CreateContextExt = nullptr;
  decltype(&OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&OSMesaGetProcAddress) GetProcAddress = nullptr;
};

// Opens libOSMesa (the library CMake found, else its run-time name) and looks the entry points up; throws
// std::runtime_error naming what is missing. The library stays loaded until the process ends (unloading
// LLVM while its exit handlers are registered is not safe), so opening it again costs a lookup.
OsMesaLibrary open_osmesa();

}  // namespace rastray::glref

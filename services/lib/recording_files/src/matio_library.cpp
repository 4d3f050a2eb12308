#include "matio_library.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace ddsbot::recording {

namespace {

// The SONAME of the libmatio this was built against (CMake reads it from
// the library), so that the ABI the header describes is the one opened.
constexpr const char* kSoname = DDSBOT_MATIO_SONAME;

template <typename Function>
void bind(void* handle, const char* symbol, Function& function) {
  function = reinterpret_cast<Function>(dlsym(handle, symbol));
  if (function == nullptr) {
    throw std::runtime_error(std::string(kSoname) + " has no " + symbol +
                             ": not the matio this was built against");
  }
}

MatioLibrary open_matio() {
  void* handle = dlopen(kSoname, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("MAT files need ") + kSoname +
                             " (Debian: apt-get install libmatio11): " +
                             (why != nullptr ? why : "not found"));
  }
  // Never closed: its functions are used until the process ends.
  MatioLibrary library{};
  bind(handle, "Mat_CreateVer", library.create_ver);
  bind(handle, "Mat_Open", library.open);
  bind(handle, "Mat_Close", library.close);
  bind(handle, "Mat_VarCreate", library.var_create);
  bind(handle, "Mat_VarWrite", library.var_write);
  bind(handle, "Mat_VarReadNext", library.var_read_next);
  bind(handle, "Mat_VarFree", library.var_free);
  return library;
}

}  // namespace

const MatioLibrary& matio() {
  static const MatioLibrary library = open_matio();  // thread-safe, once
  return library;
}

}  // namespace ddsbot::recording

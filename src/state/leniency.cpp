#include "state/leniency.h"

#include <dlfcn.h>
#include <execinfo.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace utahgl {
namespace {

bool env_flag(const char* name) {
  const char* s = std::getenv(name);
  return s && s[0] == '1' && !s[1];
}

const char* error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "error";
  }
}

bool is_entry_point(const char* name) {
  return name && (std::strncmp(name, "gl", 2) == 0 || std::strncmp(name, "OSMesa", 6) == 0);
}

// The outermost exported entry point of this library on the stack: the
// command the program called (glCallList for a command a list executes).
// Entry points keep their frames: api/ is built without sibling calls.
const char* calling_command() {
  void* frames[64];
  const int n = backtrace(frames, 64);
  Dl_info self{};
  if (!dladdr(reinterpret_cast<void*>(&log_error), &self)) return nullptr;
  const char* command = nullptr;
  for (int i = 1; i < n; ++i) {
    Dl_info info{};
    if (!dladdr(frames[i], &info) || info.dli_fbase != self.dli_fbase) {
      if (command) break;
      continue;
    }
    if (is_entry_point(info.dli_sname)) command = info.dli_sname;
  }
  return command;
}

}  // namespace

bool strict_from_environment() { return env_flag("UTAHGL_STRICT"); }

bool log_errors_from_environment() { return env_flag("UTAHGL_DEBUG_ERRORS"); }

void log_error(GLenum error) {
  const char* command = calling_command();
  std::fprintf(stderr, "utahgl: %s (0x%04x) in %s\n", error_name(error), error,
               command ? command : "an unknown command");
}

}  // namespace utahgl

// Every GL 1.x entry point exists, so legacy programs load; a command not
// implemented yet is a weak definition here that the real one overrides at
// link time. It raises the error the spec gives for an unknown enum (its
// first parameter names what the command acts on) or, taking no enum,
// INVALID_OPERATION; it changes nothing. The README support matrix lists them.
#include <type_traits>

#include "api/entry.h"

namespace utahgl::api {
namespace {

template <typename R>
R unimplemented(bool first_param_is_enum) {
  if (Context* ctx = current_context()) {
    const bool enum_error = first_param_is_enum && !ctx->begin_end.inside;
    record_error(*ctx, enum_error ? GL_INVALID_ENUM : GL_INVALID_OPERATION);
  }
  if constexpr (!std::is_void_v<R>) return R{};
}

}  // namespace
}  // namespace utahgl::api

#pragma GCC diagnostic ignored "-Wunused-parameter"

#define UTAHGL_COMMAND(ret, name, params, args, first_param_is_enum)                 \
  extern "C" __attribute__((weak, visibility("default"))) ret APIENTRY name params { \
    return utahgl::api::unimplemented<ret>(first_param_is_enum);                     \
  }
#include "api/generated/gl_commands.inc"
#undef UTAHGL_COMMAND

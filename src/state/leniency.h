// Mesa's harmless leniencies (state/leniencies.inc) and the switch that turns
// them off, and the log of recorded errors (UTAHGL_DEBUG_ERRORS).
#pragma once

#include <GL/gl.h>

namespace utahgl {

enum class Leniency {
#define UTAHGL_LENIENCY(id, section, rule, lenient, strict) id,
#include "state/leniencies.inc"
#undef UTAHGL_LENIENCY
};

// UTAHGL_STRICT=1 in the environment: every leniency off. Read by each context
// at its creation.
bool strict_from_environment();

// UTAHGL_DEBUG_ERRORS=1 in the environment: each recorded error is logged.
bool log_errors_from_environment();

// Writes "utahgl: GL_<error> in <command>" to stderr; the command is the
// outermost GL entry point on the calling thread's stack.
void log_error(GLenum error);

}  // namespace utahgl

// The extensions GL_EXTENSIONS lists are GL 1.x features under other names
// (tools/glgen.py): each of their commands is the core command.
#include "api/entry.h"

// EXT_vertex_array's pointer commands take a `count` the core ones do not
// keep; their aliases ignore it (as Mesa does).
#pragma GCC diagnostic ignored "-Wunused-parameter"

#define UTAHGL_ALIAS(ret, name, core, params, args) \
  UTAHGL_EXPORT ret APIENTRY name params { return core args; }
#include "api/generated/gl_aliases.inc"
#undef UTAHGL_ALIAS

// §2.11: matrices derived from the transformation state, recomputed lazily.
#pragma once

#include "state/context.h"

namespace utahgl::geometry {

// Recomputes ctx.derived when kDirtyMatrices is set, then clears that bit.
void update_derived_state(Context& ctx);

}  // namespace utahgl::geometry

// The per-vertex stages in order: derived state, transformation (§2.11),
// lighting or colour pass-through (§2.14), clip codes (§2.12), window
// coordinates (§2.11.1). Each fills structure-of-arrays buffers of `ws`.
#pragma once

#include "geometry/primitives.h"
#include "geometry/workspace.h"
#include "state/context.h"
#include "state/vertex_batch.h"

namespace utahgl::geometry {

void process_vertices(Context& ctx, const VertexBatch& batch, const PrimitiveSetup& setup,
                      Workspace& ws);

}  // namespace utahgl::geometry

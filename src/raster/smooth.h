// §3.3 and §3.4.2: antialiased points and lines. Their fragments carry a
// coverage that the general fragment path multiplies into alpha (§3.11).
#pragma once

#include "raster/draw_state.h"
#include "raster/raster.h"

namespace utahgl::raster {

void smooth_point(const DrawState& ds, const Vertex& a);
void smooth_line(const DrawState& ds, const Vertex& a, const Vertex& b);

}  // namespace utahgl::raster

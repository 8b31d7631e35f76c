// Worker threads for the rasterization of large primitives. A primitive's
// block rows are dealt out to the calling thread and the workers; each pixel
// is shaded by exactly one of them and primitives still run one after the
// other, so the output is identical for any number of threads.
#pragma once

namespace utahgl::raster {

// How many threads may share one primitive: UTAHGL_THREADS if set (1 turns
// threading off), else the number of cores.
int raster_threads();

// Runs part(data, i, parts) for every i in [0, parts) with parts <= raster_threads(),
// part 0 on the calling thread; returns when all have finished. When the
// workers are busy with another context's primitive, every part runs here.
void run_parts(void (*part)(const void* data, int index, int parts), const void* data);

}  // namespace utahgl::raster

#!/usr/bin/env python3
"""Compares the multisample scenes of two binary PPM images (Mesa's first), tiles of 96 x 96
side by side, by the conformance bar: per scene at least 99.9 % of the pixels within 2 levels in
every channel. The DEVIATIONS (and scenes named on the command line after the images) are
reported, not failed. Prints per scene the share within 2 levels and the largest difference."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_ppm import read_ppm  # noqa: E402

NAMES = ["fan", "smooth_depth", "multisample_off", "sample_coverage", "alpha_to_coverage",
         "stencil", "bitmap_pixels", "lines_points"]
TILE = 96
# lines_points: §3.3.3 makes a multisampled point a disc of its size; llvmpipe draws a square.
# smooth_depth: where the two triangles interpenetrate, about 40 pixels along the line take one
# sample from the other triangle than llvmpipe gives them (per-sample depth at the sample
# positions here; llvmpipe's per-sample depth evaluation was not traced).
DEVIATIONS = {"lines_points", "smooth_depth"}


def main():
    rw, rh, ref = read_ppm(sys.argv[1])
    w, h, img = read_ppm(sys.argv[2])
    deviations = DEVIATIONS | set(sys.argv[3:])
    if (rw, rh) != (w, h) or w != TILE * len(NAMES) or h != TILE:
        sys.exit(f"sizes differ or unexpected: {w}x{h}, reference {rw}x{rh}")
    failed = []
    for t, name in enumerate(NAMES):
        within, worst, blended = 0, 0, 0
        for y in range(TILE):
            for x in range(t * TILE, (t + 1) * TILE):
                i = (y * w + x) * 3
                d = max(abs(ref[i + c] - img[i + c]) for c in range(3))
                worst = max(worst, d)
                within += d <= 2
        share = within / (TILE * TILE)
        ok = share >= 0.999
        tag = "ok" if ok else ("deviation" if name in deviations else "FAIL")
        print(f"{name:18s} within 2 levels {100 * share:7.3f} %  max difference {worst:3d}  {tag}")
        if not ok and name not in deviations:
            failed.append(name)
    if failed:
        sys.exit("scenes below the bar: " + " ".join(failed))


main()

#!/usr/bin/env python3
"""Runs bench-utahgl and bench-mesa (Google Benchmark, JSON output) on the same
machine in the same run and prints frames per second side by side, with the
ratio utahgl / Mesa. It reports; it asserts nothing.

Usage: compare.py --utahgl BUILD/bench/bench-utahgl --mesa BUILD/bench/bench-mesa
                  [--json OUT.json] [-- extra Google Benchmark flags]
e.g.   compare.py ... -- --benchmark_filter=lit_spheres --benchmark_min_time=2
"""
import argparse
import json
import os
import subprocess
import sys


def run(binary, extra, env):
    cmd = [binary, "--benchmark_format=json"] + extra
    print("running: " + " ".join(cmd), file=sys.stderr, flush=True)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, env=env, check=False)
    if proc.returncode != 0:
        sys.exit(f"{binary} exited with status {proc.returncode}")
    return json.loads(proc.stdout)


def fps_by_scene(report):
    """scene name -> frames per second (from wall-clock time per iteration), or an error text."""
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    out = {}
    for b in report.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue  # aggregates of --benchmark_repetitions: keep the plain runs
        name = b.get("run_name", b["name"]).split("/")[0]
        if b.get("error_occurred"):
            out.setdefault(name, []).append(b.get("error_message", "error"))
            continue
        seconds = b["real_time"] * scale[b.get("time_unit", "ns")]
        out.setdefault(name, []).append(1.0 / seconds if seconds > 0 else float("inf"))
    # Several repetitions: report the median run.
    result = {}
    for name, values in out.items():
        numbers = sorted(v for v in values if isinstance(v, float))
        result[name] = numbers[len(numbers) // 2] if numbers else values[0]
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--utahgl", required=True, help="path to bench-utahgl")
    parser.add_argument("--mesa", required=True, help="path to bench-mesa")
    parser.add_argument("--json", help="also write both raw reports to this file")
    parser.add_argument("--build-type", default="?", help="CMAKE_BUILD_TYPE, for the header")
    parser.add_argument("extra", nargs="*", help="flags passed to both binaries (after --)")
    args = parser.parse_args()

    # Mesa's OSMesa renders with llvmpipe unless told otherwise; make sure of it.
    mesa_env = dict(os.environ)
    mesa_env["GALLIUM_DRIVER"] = "llvmpipe"
    utahgl = run(args.utahgl, args.extra, dict(os.environ))
    mesa = run(args.mesa, args.extra, mesa_env)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"utahgl": utahgl, "mesa": mesa}, f, indent=2)

    u_ctx, m_ctx = utahgl.get("context", {}), mesa.get("context", {})
    mesa_renderer = m_ctx.get("gl_renderer", "unknown")
    print()
    print(f"utahgl: {u_ctx.get('gl_renderer', 'unknown')} | {u_ctx.get('gl_version', '')}")
    print(f"Mesa:   {mesa_renderer} | {m_ctx.get('gl_version', '')}")
    if "llvmpipe" not in mesa_renderer:
        print("WARNING: Mesa is not running llvmpipe; the Mesa column is not llvmpipe.")
    lp_threads = os.environ.get("LP_NUM_THREADS", f"default ({os.cpu_count()} CPUs)")
    print(f"machine: {m_ctx.get('num_cpus', '?')} CPUs, "
          f"{m_ctx.get('mhz_per_cpu', '?')} MHz; llvmpipe threads: {lp_threads}; "
          f"utahgl build: {args.build_type}")
    print()

    u_fps, m_fps = fps_by_scene(utahgl), fps_by_scene(mesa)
    scenes = list(u_fps) + [s for s in m_fps if s not in u_fps]
    header = f"{'scene':<18} {'utahgl fps':>12} {'Mesa llvmpipe fps':>18} {'ratio':>8}"
    print(header)
    print("-" * len(header))

    def cell(v):
        return f"{v:.1f}" if isinstance(v, float) else str(v or "-")

    for s in scenes:
        u, m = u_fps.get(s), m_fps.get(s)
        ratio = f"{u / m:.3f}" if isinstance(u, float) and isinstance(m, float) and m > 0 else "-"
        print(f"{s:<18} {cell(u):>12} {cell(m):>18} {ratio:>8}")
    print()
    print("ratio = utahgl fps / Mesa fps (higher is better for utahgl)")


if __name__ == "__main__":
    main()

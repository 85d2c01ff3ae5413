#!/usr/bin/env python3
"""Runs `tspline_fit` over meshes and tolerances and prints a markdown table of the results.

For every mesh and tolerance pair: vertices, genus, boundary loops, control points, Bezier
patches, the achieved two-sided distance and cell normal error (from the report), the time of
every stage, the peak memory of the run, and, with --baseline, the control points of a uniform
tensor-product fit to the same tolerances measured in the same run.

With --loop-steps 0,1,2 every mesh is also run after 1 and 2 Loop subdivisions (about 4x and 16x
the vertices, by `loop_subdivide`), and a second table gives the time and peak memory of each
size against the unsubdivided run of the same invocation: the scaling with mesh size alone.

Usage: end_to_end_table.py [--bin build/bin] [--tolerances 0.002/0.1,0.001/0.1] [--baseline]
                           [--loop-steps 0,1,2] MESH...
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time


def peak_memory_mb(command):
    """Peak resident memory of one run of `command`, from the rusage of that child alone."""
    pid = os.fork()
    if pid == 0:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        os.execv(command[0], command)
    _, status, usage = os.wait4(pid, 0)
    return usage.ru_maxrss / 1024.0, os.waitstatus_to_exitcode(status)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", default=os.path.join("build", "bin"), help="folder of tspline_fit and uniform_fit")
    parser.add_argument("--tolerances", default="0.002/0.1,0.001/0.1",
                        help="comma-separated position/normal pairs (default 0.002/0.1,0.001/0.1)")
    parser.add_argument("--baseline", action="store_true", help="also run the uniform tensor-product baseline")
    parser.add_argument("--loop-steps", default="0",
                        help="comma-separated numbers of Loop subdivisions of every mesh (default 0: the mesh as given)")
    parser.add_argument("meshes", nargs="+")
    args = parser.parse_args()
    loop_steps = [int(x) for x in args.loop_steps.split(",")]
    tolerances = [tuple(float(x) for x in pair.split("/")) for pair in args.tolerances.split(",")]
    tspline_fit = os.path.join(args.bin, "tspline_fit")
    uniform_fit = os.path.join(args.bin, "uniform_fit")

    header = ["mesh", "V", "genus", "loops", "pos. tol.", "normal tol.", "status", "control points",
              "Bezier patches", "dist. mesh->S", "dist. S->mesh", "max cell normal err.", "layout", "stage times (s)",
              "total (s)", "peak MB"]
    if args.baseline:
        header += ["uniform CPs", "ratio"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    scaling = []  # (name, steps, tolerances, vertices, seconds, peak MB)
    with tempfile.TemporaryDirectory() as scratch:
        for given, steps in ((m, k) for m in args.meshes for k in loop_steps):
            mesh, name = given, os.path.basename(given)
            if steps > 0:
                mesh = os.path.join(scratch, f"{os.path.splitext(name)[0]}_loop{steps}.off")
                made = subprocess.run([os.path.join(args.bin, "loop_subdivide"), given, str(steps), mesh],
                                      capture_output=True, text=True)
                if made.returncode != 0:
                    print(f"| {name} loop {steps} | subdivision failed: {made.stderr.strip()} |")
                    continue
                name += f" (Loop {steps})"
            for position, normal in tolerances:
                base = os.path.join(scratch, f"{os.path.splitext(os.path.basename(mesh))[0]}_{position}")
                command = [tspline_fit, mesh, "--quiet", "--force", "--output", base,
                           "--position-tolerance", str(position), "--normal-tolerance", str(normal)]
                start = time.perf_counter()
                peak, code = peak_memory_mb(command)
                seconds = time.perf_counter() - start
                report_path = base + ".report.json"
                if not os.path.exists(report_path):
                    print(f"| {name} | | | | {position} | {normal} | exit {code}, no report |" + " |" * (len(header) - 7))
                    continue
                with open(report_path) as f:
                    r = json.load(f)
                res = r.get("result", {})
                lay = r.get("layout", {})
                stages = ", ".join(f"{k} {v:.2f}" for k, v in r["timings_s"].items() if k != "total")
                row = [name, r["input"]["vertices"], ",".join(map(str, r["input"]["genus"])),
                       ",".join(map(str, r["input"]["boundary_loops"])), position, normal,
                       f"{r['status']} (exit {code})", res.get("control_points", ""), res.get("bezier_patches", ""),
                       f"{100 * res.get('max_distance_mesh_to_surface', 0):.3f}%",
                       f"{100 * res.get('max_distance_surface_to_mesh', 0):.3f}%",
                       f"{res.get('max_cell_normal_error', 0):.3f}",
                       f"{lay.get('method', '')} ({lay.get('patches', '')} rect.)", stages, f"{seconds:.1f}",
                       f"{peak:.0f}"]
                if args.baseline:
                    b = subprocess.run([uniform_fit, mesh, str(position), str(normal)], capture_output=True, text=True)
                    if b.returncode == 0:
                        u = json.loads(b.stdout)
                        best = u.get("best", {})
                        cps = (u["control_points"] if u["converged"] else
                               f">{u['control_points']} (closest: {best.get('control_points', '')} at "
                               f"{100 * best.get('position_error', 0):.3f}%, {best.get('normal_error', 0):.3f})")
                        ratio = (f"{res['control_points'] / u['control_points']:.2f}"
                                 if u["converged"] and res.get("control_points") else "")
                        row += [cps, ratio]
                    else:
                        row += [f"exit {b.returncode}", ""]
                print("| " + " | ".join(str(x) for x in row) + " |", flush=True)
                scaling.append((os.path.basename(given), steps, (position, normal), r["input"]["vertices"], seconds, peak))
    if len(loop_steps) > 1:
        print_scaling(scaling)
    return 0


def print_scaling(rows):
    """Time and memory of every subdivided run against the unsubdivided run of the same mesh."""
    print()
    print("| mesh | tolerances | V | V ratio | total (s) | time ratio | peak MB | memory ratio |")
    print("|---|---|---|---|---|---|---|---|")
    base = {(m, t): (v, s, p) for m, k, t, v, s, p in rows if k == 0}
    for m, k, t, v, s, p in rows:
        v0, s0, p0 = base.get((m, t), (None, None, None))
        ratios = [f"{v / v0:.1f}", f"{s / s0:.2f}", f"{p / p0:.2f}"] if v0 else ["", "", ""]
        print(f"| {m} (Loop {k}) | {t[0]}/{t[1]} | {v} | {ratios[0]} | {s:.1f} | {ratios[1]} | {p:.0f} | {ratios[2]} |")


if __name__ == "__main__":
    sys.exit(main())

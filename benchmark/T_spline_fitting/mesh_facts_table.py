#!/usr/bin/env python3
"""Runs `tspline_fit --info --json` over meshes and prints a markdown table of their facts.

Usage: mesh_facts_table.py [--tspline-fit build/bin/tspline_fit] MESH...
"""
import argparse
import json
import os
import subprocess
import sys
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tspline-fit", default=os.path.join("build", "bin", "tspline_fit"))
    parser.add_argument("meshes", nargs="+")
    args = parser.parse_args()

    print("| mesh | V stored | V | E | F | comp. | genus | boundary loops | manifold | orientation | bbox diag. | repairs | time (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for mesh in args.meshes:
        start = time.perf_counter()
        run = subprocess.run([args.tspline_fit, "--info", "--json", mesh], capture_output=True, text=True)
        seconds = time.perf_counter() - start
        name = os.path.basename(mesh)
        if run.returncode != 0:
            message = run.stderr.strip().replace("|", "/")[:160]
            print(f"| {name} | exit {run.returncode}: {message} |||||||||||| {seconds:.2f} |")
            continue
        f = json.loads(run.stdout)
        repairs = ", ".join(f"{k} {v}" for k, v in f["repairs"].items() if v) or "none"
        genus = ",".join(str(g) for g in f["genus"])
        loops = ",".join(str(b) for b in f["boundary_loops"])
        print(f"| {name} | {f['input']['vertices']} | {f['vertices']} | {f['edges']} | {f['faces']} | {f['components']} | "
              f"{genus} | {loops} | {'yes' if f['manifold'] else 'no'} | {f['orientation']} | {f['bbox_diagonal']:.4g} | "
              f"{repairs} | {seconds:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

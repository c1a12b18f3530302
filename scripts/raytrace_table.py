#!/usr/bin/env python3
"""Times the RayTracer at recursion depth 0 to 3 with `lucent bench` and writes the table of
docs/raytracing-performance.md: for each data set and image size the median frame time per
depth and its ratio to depth 0 (the plain ray caster's image), the depths' frames
interleaved in one run so that the ratios hold on a busy machine.

usage: scripts/raytrace_table.py [--lucent build/bin/lucent] [--sizes 256x256,512x512]
                                 [--frames 5] [--out docs/raytracing-performance.md]
"""
import os
import sys

import benchlib

ROOT = benchlib.ROOT

# (label, network, what its secondary rays do)
SCENES = [
    ("MRI (Colin27, 181×217×181)", "raytrace-mri.xml", "half mirror, r 0.4"),
    ("glass sphere in a Cornell box (64³)", "raytrace-cornell.xml", "glass, r 0.1, t 0.9, n 1.5"),
    ("binary hollow cube (48³)", "raytrace-binary.xml", "glass, r 0.2, t 0.8, n 1.33"),
]


def bench(lucent, network, size, frames):
    return benchlib.bench(lucent, os.path.join(ROOT, "networks", network), size, frames,
                          "--orbit", "10", "--vary", "raytracer.depth=0,1,2,3")


def passes(config):
    for p in config["processors"]:
        if p["type"] == "RayTracer":
            return int((p.get("stats") or {}).get("passes", 0))
    return 0


def main():
    ap = benchlib.parser(__doc__, "docs/raytracing-performance.md")
    ap.add_argument("--sizes", default="256x256,512x512")
    a = ap.parse_args()

    load = os.getloadavg()[0]
    rows, renderer = [], ""
    for label, network, what in SCENES:
        for size in a.sizes.split(","):
            configs, renderer = bench(a.lucent, network, size, a.frames)
            ms = [c["frame_ms_median"] for c in configs]
            rows.append((label, what, size, ms, [passes(c) for c in configs],
                         configs[-1]["gpu_bytes"]))
            print(f"{label} {size}: " + ", ".join(f"{m:.0f}" for m in ms) + " ms", file=sys.stderr)

    lines = [
        "# Ray tracing: frame times",
        "",
        "Made by `python3 scripts/raytrace_table.py` (do not edit by hand): `lucent bench",
        "--vary raytracer.depth=0,1,2,3 --orbit 10` on each `networks/raytrace-*.xml` network,",
        f"median of {a.frames} frames after one warm-up frame; the camera orbits 10° per frame, so",
        "every frame is rendered anew. The four depths' frames alternate within one run. Depth 0",
        "is the plain ray caster's image; the ratio is to it. *Passes* counts the ray-casting",
        "passes at that depth (a pass whose rays all have weight 0 is left out at compile time,",
        "one with some dead pixels still runs over the whole image).",
        "",
        benchlib.machine(renderer, load) + ".",
        "",
        "| data set | secondary rays | size | depth 0, ms | depth 1 | depth 2 | depth 3 | passes | GPU memory at depth 3, MB |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for label, what, size, ms, npasses, gb in rows:
        cells = [f"{ms[d]:.0f} ({ms[d] / ms[0]:.2f}×)" for d in (1, 2, 3)]
        lines.append(f"| {label} | {what} | {size.replace('x', '×')} | {ms[0]:.0f} | " +
                     " | ".join(cells) + f" | {'/'.join(str(p) for p in npasses)} | {gb / 1048576:.1f} |")
    lines.append("")
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

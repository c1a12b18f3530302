#!/usr/bin/env python3
"""Times every shadow technique on the MRI with `lucent bench` and writes the table of
docs/shadows-performance.md: each technique's frame time with the light fixed (the camera
orbits, caches are reused) and with the light moving every frame (caches are rebuilt), beside
the unshadowed frame.

usage: scripts/shadow_table.py [--lucent build/bin/lucent] [--size 512x512] [--frames 5]
                               [--out docs/shadows-performance.md]
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (label, network, extra --set options)
TECHNIQUES = [
    ("none (unshadowed)", "shadows-volume.xml", ["raycaster.shadows=none"]),
    ("opaque shadow rays", "shadows-opaquerays.xml", []),
    ("alpha shadow rays", "shadows-alpharays.xml", []),
    ("shadow map (1024², 3×3 PCF)", "shadows-shadowmap.xml", []),
    ("deep shadow map (512², 16 layers, ε 0.01)", "shadows-deepshadowmap.xml", []),
    ("shadow volume (128 cells)", "shadows-volume.xml", []),
]


def bench(lucent, network, sets, size, frames, orbit, light_orbit):
    cmd = [lucent, "bench", os.path.join(ROOT, "networks", network), "--json", "--size", size,
           "--frames", str(frames), "--warmup", "1"]
    if orbit:
        cmd += ["--orbit", str(orbit)]
    if light_orbit:
        cmd += ["--light-orbit", str(light_orbit)]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lucent", default=os.path.join(ROOT, "build", "bin", "lucent"))
    ap.add_argument("--size", default="512x512")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "shadows-performance.md"))
    a = ap.parse_args()

    load = os.getloadavg()[0]
    rows, renderer = [], ""
    for label, network, sets in TECHNIQUES:
        fixed = bench(a.lucent, network, sets, a.size, a.frames, 10, 0)
        moving = bench(a.lucent, network, sets, a.size, a.frames, 0, 10)
        renderer = fixed["renderer"]
        f, m = fixed["configs"][0], moving["configs"][0]
        if "error" in f or "error" in m:
            sys.exit(f"{network}: {f.get('error') or m.get('error')}")
        rows.append((label, f["frame_ms_median"], f["frame_ms_p10"], f["frame_ms_p90"],
                     m["frame_ms_median"], f["gpu_bytes"]))
        print(f"{label}: fixed {f['frame_ms_median']:.0f} ms, moving {m['frame_ms_median']:.0f} ms",
              file=sys.stderr)

    base = rows[0][1]
    lines = [
        "# Shadows: frame times",
        "",
        "Made by `python3 scripts/shadow_table.py` (do not edit by hand): `lucent bench` on the",
        f"`networks/shadows-*.xml` MRI networks at {a.size}, median of {a.frames} frames after one",
        "warm-up frame. *Light fixed*: the camera orbits 10° per frame and the shadow caches are",
        "reused. *Light moving*: the light orbits 10° per frame, so every light-dependent cache is",
        "rebuilt each frame. Ratios are to the unshadowed frame with the light fixed.",
        "",
        f"Machine: {cpu_model()}, {os.cpu_count()} cores, {renderer}; "
        f"{datetime.date.today().isoformat()}; load average {load:.1f} when it started "
        "(other work on the machine slows every row alike, so compare the ratios).",
        "",
        "| technique | light fixed, ms (p10-p90) | ratio | light moving, ms | ratio | GPU memory, MB |",
        "|---|---|---|---|---|---|",
    ]
    for label, fm, p10, p90, mm, gb in rows:
        lines.append(f"| {label} | {fm:.0f} ({p10:.0f}-{p90:.0f}) | {fm / base:.2f}× | {mm:.0f} | "
                     f"{mm / base:.2f}× | {gb / 1048576:.1f} |")
    lines.append("")
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

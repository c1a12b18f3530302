#!/usr/bin/env python3
"""Times every shadow technique on the MRI with `lucent bench` and writes the table of
docs/shadows-performance.md: each technique's frame time with the light fixed (the camera
orbits, caches are reused) and with the light moving every frame (caches are rebuilt), beside
the unshadowed frame. --volume FILE measures on that volume in place of the MRI (issue #10
states its goals for a 256^3 head: scripts/resample_nifti.py), and then writes
out/shadows-performance-<volume>.md unless --out says otherwise.

usage: scripts/shadow_table.py [--lucent build/bin/lucent] [--size 512x512] [--frames 5]
                               [--out docs/shadows-performance.md] [--volume FILE]
"""
import os
import sys

import benchlib

ROOT = benchlib.ROOT

# (label, network, the technique's `shadows` value)
TECHNIQUES = [
    ("opaque shadow rays", "shadows-opaquerays.xml", "opaqueRays"),
    ("alpha shadow rays", "shadows-alpharays.xml", "alphaRays"),
    ("shadow map (1024², 3×3 PCF)", "shadows-shadowmap.xml", "shadowMap"),
    ("deep shadow map (512², 16 layers, ε 0.01, nearest)", "shadows-deepshadowmap.xml", "deepShadowMap"),
    ("shadow volume (128 cells)", "shadows-volume.xml", "shadowVolume"),
]


def bench(lucent, network, technique, size, frames, orbit, light_orbit, volume=None):
    """One interleaved run of the network without shadows and with `technique` (on `volume`
    where given)."""
    extra = ["--vary", f"raycaster.shadows=none,{technique}", *benchlib.volume_set(volume)]
    if orbit:
        extra += ["--orbit", str(orbit)]
    if light_orbit:
        extra += ["--light-orbit", str(light_orbit)]
    return benchlib.bench(lucent, os.path.join(ROOT, "networks", network), size, frames, *extra)


def main():
    ap = benchlib.parser(__doc__, "docs/shadows-performance.md")
    ap.add_argument("--size", default="512x512")
    benchlib.add_volume_option(ap)
    ap.set_defaults(out=None)
    a = ap.parse_args()
    volume = benchlib.volume_of(a, "shadow_table")
    if a.out is None:
        a.out = (os.path.join(ROOT, "out", f"shadows-performance-{os.path.basename(volume).split('.')[0]}.md")
                 if volume else os.path.join(ROOT, "docs", "shadows-performance.md"))
        os.makedirs(os.path.dirname(a.out), exist_ok=True)

    load = os.getloadavg()[0]
    rows, renderer = [], ""
    for label, network, technique in TECHNIQUES:
        (fixed, renderer) = bench(a.lucent, network, technique, a.size, a.frames, 10, 0, volume)
        (moving, _) = bench(a.lucent, network, technique, a.size, a.frames, 0, 10, volume)
        none_f, tech_f = fixed
        none_m, tech_m = moving
        rows.append((label, none_f["frame_ms_median"], tech_f["frame_ms_median"],
                     tech_f["frame_ms_p10"], tech_f["frame_ms_p90"], none_m["frame_ms_median"],
                     tech_m["frame_ms_median"], tech_f["gpu_bytes"]))
        print(f"{label}: unshadowed {none_f['frame_ms_median']:.0f} ms, fixed "
              f"{tech_f['frame_ms_median']:.0f} ms, moving {tech_m['frame_ms_median']:.0f} ms",
              file=sys.stderr)

    lines = [
        "# Shadows: frame times",
        "",
        "Made by `python3 scripts/shadow_table.py` (do not edit by hand): `lucent bench` on the",
        f"`networks/shadows-*.xml` MRI networks at {a.size}, median of {a.frames} frames after one",
        "warm-up frame. Each row is two runs of `lucent bench --vary raycaster.shadows=none,<technique>`,",
        "whose frames alternate between the unshadowed network and the shadowed one, so the",
        "ratio holds even on a busy machine. *Light fixed*: the camera orbits 10° per frame and",
        "the shadow caches are reused. *Light moving*: the light orbits 10° per frame, so every",
        "light-dependent cache is rebuilt each frame. Ratios are to the unshadowed frames of the",
        "same run.",
        "",
        benchlib.machine(renderer, load, f"volume {os.path.basename(volume)}; " if volume else "") + ".",
        "",
        "| technique | unshadowed, ms | light fixed, ms (p10-p90) | ratio | light moving, ms | ratio | GPU memory, MiB |",
        "|---|---|---|---|---|---|---|",
    ]
    for label, nf, tf, p10, p90, nm, tm, gb in rows:
        lines.append(f"| {label} | {nf:.0f} | {tf:.0f} ({p10:.0f}-{p90:.0f}) | {tf / nf:.2f}× | "
                     f"{tm:.0f} | {tm / nm:.2f}× | {gb / 1048576:.1f} |")
    lines.append("")
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

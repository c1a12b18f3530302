#!/usr/bin/env python3
"""Times Lucent's Raycaster per sample against the llvmpipe floor of issue #10: the bare
ray-casting loop of tests/bench/floor/raycaster.frag (fetch, classify, composite, early
termination), which the Raycaster draws in place of its own shader when that folder comes
first on LUCENT_SHADER_PATH. Rounds alternate the floor and Lucent so that both see the same
load; each round's ratio is Lucent's raycaster GPU time per sample taken over the floor's,
and the table gives the median over the rounds.

--volume FILE measures every row and the floor on that volume in place of the networks' MRI
(scripts/resample_nifti.py makes the 256^3 one of issue #10's goal).

usage: scripts/floor_compare.py [--lucent build/bin/lucent] [--size 512x512] [--frames 5]
                                [--rounds 5] [--out out/floor.md] [--volume FILE]
"""
import os
import statistics
import sys

import benchlib

ROOT = benchlib.ROOT
FLOOR_SHADERS = os.path.join(ROOT, "tests", "bench", "floor")

# (label, network, --vary values): Lucent's configurations measured against the floor.
MODES = [
    ("unshaded, skipping off", "showcase.xml",
     ["raycaster.shading=none", "raycaster.emptySpaceSkipping=false"]),
    ("unshaded", "showcase.xml", ["raycaster.shading=none"]),
    ("Blinn-Phong, precomputed gradients", "mri-precomputed.xml", []),
    ("Blinn-Phong, 8-bit precomputed gradients (`gradients.format=unorm8`)", "mri-precomputed.xml",
     ["gradients.format=unorm8"]),
    ("Blinn-Phong, central differences", "mri-phong.xml", []),
    # The same shaded samples over whole rays: what a shaded sample costs without the
    # per-ray work of skipping spread over fewer samples.
    ("Blinn-Phong, 8-bit precomputed gradients, skipping off", "mri-precomputed.xml",
     ["gradients.format=unorm8", "raycaster.emptySpaceSkipping=false"]),
]


def per_sample(configs):
    """(ns per sample of the raycaster's GPU time, samples) of the run's only configuration."""
    c = configs[0]
    rc = next(p for p in c["processors"] if p["name"] == "raycaster")
    samples = rc["stats"].get("samples", 0)
    if not samples:
        sys.exit("the raycaster counted no samples")
    return rc["gpu_ms"] * 1e6 / samples, samples


def run(lucent, network, values, size, frames, floor, volume=None):
    """One bench run of the network with these --vary values, Lucent's shaders or the floor,
    on `volume` where given."""
    env = dict(os.environ)
    if floor:
        env["LUCENT_SHADER_PATH"] = FLOOR_SHADERS
    extra = ["--count-samples", "--orbit", "10", *benchlib.volume_set(volume)]
    for v in values:
        extra += ["--vary", v]
    configs, renderer = benchlib.bench(lucent, os.path.join(ROOT, "networks", network), size,
                                       frames, *extra, env=env)
    return per_sample(configs), renderer


def main():
    ap = benchlib.parser(__doc__, "out/floor.md")
    ap.add_argument("--size", default="512x512")
    ap.add_argument("--rounds", type=int, default=5)
    benchlib.add_volume_option(ap)
    a = ap.parse_args()
    volume = benchlib.volume_of(a, "floor_compare")
    load = os.getloadavg()[0]
    ratios = {label: [] for label, _, _ in MODES}
    lucent_ns = {label: [] for label, _, _ in MODES}
    floor_ns, counts = [], {}
    renderer = ""
    for r in range(a.rounds):
        # The floor casts every ray of the box's rectangle, as it always has: the Raycaster's
        # leaving out of pixels without occupied bricks (skipEmptyPixels) is Lucent's, not the
        # floor's.
        (f_ns, f_samples), renderer = run(a.lucent, "showcase.xml",
                                          ["raycaster.shading=none", "raycaster.skipEmptyPixels=false"],
                                          a.size, a.frames, True, volume)
        floor_ns.append(f_ns)
        counts["floor"] = f_samples
        line = f"round {r + 1}/{a.rounds}: floor {f_ns:.1f} ns/sample"
        for label, network, values in MODES:
            (ns, samples), _ = run(a.lucent, network, values, a.size, a.frames, False, volume)
            lucent_ns[label].append(ns)
            ratios[label].append(ns / f_ns)
            counts[label] = samples
            line += f", {label} {ns:.1f}"
        print(line, file=sys.stderr)
    lines = [benchlib.machine(renderer, load) +
             f"; {a.size}, sample distance 0.5 voxel, median of {a.rounds} rounds, "
             f"{a.frames} frames each, camera orbiting 10° per frame" +
             (f"; volume {os.path.basename(volume)}" if volume else "") + ".", "",
             "| Raycaster | samples per frame | ns per sample (GPU) | / floor |",
             "|---|---|---|---|",
             f"| the floor (`tests/bench/floor`), {os.path.basename(volume) if volume else 'MRI'} | {counts['floor'] / 1e6:.1f} M | "
             f"{statistics.median(floor_ns):.1f} | 1 |"]
    for label, network, values in MODES:
        lines.append(f"| {label} (`{network}`) | {counts[label] / 1e6:.1f} M | "
                     f"{statistics.median(lucent_ns[label]):.1f} | "
                     f"{statistics.median(ratios[label]):.2f}× |")
    text = "\n".join(lines) + "\n"
    print(text)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write(text)
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

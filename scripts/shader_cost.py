#!/usr/bin/env python3
"""Instructions executed by llvmpipe's compiled shaders for one `lucent bench` frame: a
count that does not move with the machine's load, for comparing shader variants where frame
times are too noisy (docs/performance.md, "How to measure").

Each shader folder (LUCENT_SHADER_PATH, put before the source tree's shaders/) runs
`lucent bench NETWORK --frames 1 --warmup 0` under callgrind with llvmpipe on the calling
thread (LP_NUM_THREADS=0), and the script lists the functions callgrind cannot name: the
shaders llvmpipe compiled at run time, biggest first, with their instruction counts. A
shader whose code changed shows up with a different count. The others keep theirs, so
matching them between folders is easy.

Instructions are not time: a texture fetch's loads count once however long they wait for
memory, so the count overweights arithmetic (notes.md, 2026-12-17 late night). About two
minutes a folder at 256x256; folders run two at a time.

usage: scripts/shader_cost.py NETWORK [--shaders DIR]... [--size 256x256] [--top 6]
                              [--lucent build/bin/lucent] [-- BENCH ARGS...]
example: scripts/shader_cost.py networks/mri-precomputed.xml --shaders /tmp/variant \\
             -- --set gradients.format=unorm8
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys
import tempfile

import benchlib

JIT = re.compile(r"^\s*([\d,]+)\s+\([^)]*\)\s+\?\?\?:(0x[0-9a-fA-F]+)\s+\[\?\?\?\]")


def cost(lucent, network, size, shaders, extra):
    """The JIT functions' instruction counts, biggest first, and the program's total."""
    env = dict(os.environ, LP_NUM_THREADS="0")
    if shaders:
        env["LUCENT_SHADER_PATH"] = shaders
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        run = subprocess.run(["valgrind", "--tool=callgrind", "--smc-check=all",
                              f"--callgrind-out-file={out}", lucent, "bench", network, "--size", size,
                              "--frames", "1", "--warmup", "0", "--json", *extra],
                             env=env, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"shader_cost: {shaders or 'shaders/'}: lucent bench failed:\n{run.stderr[-2000:]}")
        ann = subprocess.run(["callgrind_annotate", "--inclusive=no", "--threshold=100", out],
                             capture_output=True, text=True, check=True).stdout
    total = 0
    funcs = []
    for line in ann.splitlines():
        if "PROGRAM TOTALS" in line:
            total = int(line.split()[0].replace(",", ""))
        m = JIT.match(line)
        if m:
            funcs.append(int(m.group(1).replace(",", "")))
    return sorted(funcs, reverse=True), total


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("network")
    ap.add_argument("--shaders", action="append", default=[],
                    help="a shader folder to put first (repeatable); none: the source tree's")
    ap.add_argument("--size", default="256x256")
    ap.add_argument("--top", type=int, default=6, help="JIT functions listed per folder")
    ap.add_argument("--lucent", default=os.path.join(benchlib.ROOT, "build", "bin", "lucent"))
    a = ap.parse_args(argv)
    for tool in ("valgrind", "callgrind_annotate"):
        if not shutil.which(tool):
            sys.exit(f"shader_cost: needs {tool} (apt-get install -y valgrind)")
    if not os.path.isfile(a.network):
        sys.exit(f"shader_cost: {a.network}: no such network file")
    folders = a.shaders or [""]
    for f in folders:
        if f and not os.path.isdir(f):
            sys.exit(f"shader_cost: --shaders {f}: not a folder")
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda f: cost(a.lucent, a.network, a.size, f, extra), folders))
    print(f"{a.network} at {a.size}, one frame, instructions of the JIT-compiled shaders "
          f"(callgrind), biggest first:")
    for f, (funcs, total) in zip(folders, results):
        listed = ", ".join(f"{n / 1e6:.1f} M" for n in funcs[:a.top])
        print(f"  {f or 'shaders/'}: {listed}  (all JIT {sum(funcs) / 1e6:.1f} M of {total / 1e6:.0f} M)")


if __name__ == "__main__":
    main()

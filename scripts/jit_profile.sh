#!/bin/bash
# Where llvmpipe's compiled shaders spend their time: samples a running `lucent bench` with
# perf, copies the JIT code of the hottest region out of the process with gdb, disassembles
# it and prints the share of each JIT function (llvmpipe calls a function for every texture
# lookup whose format is not RGBA8, docs/performance.md) and of the hottest instructions.
# Needs perf (Debian: linux-perf) and gdb; not part of the tests.
#
# usage: scripts/jit_profile.sh NETWORK [lucent bench options...]
#   e.g. scripts/jit_profile.sh networks/mri-precomputed.xml --set gradients.format=unorm8
# JIT_PROFILE_WAIT=30 waits 30 s instead of 8 before sampling (a 256^3 precompute takes longer).
# Writes out/jit/annotated.txt (samples, address, instruction) and out/jit/functions.txt.
set -euo pipefail
[ $# -ge 1 ] || { sed -n 2,11p "$0"; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
lucent=${LUCENT:-$root/build/bin/lucent}
out=$root/out/jit
mkdir -p "$out"
for tool in perf gdb objdump python3; do
    command -v $tool >/dev/null || { echo "jit_profile: $tool is not installed" >&2; exit 1; }
done
net=$1
shift
"$lucent" bench "$net" --size 512x512 --frames 100000 --orbit 10 "$@" >/dev/null 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
sleep "${JIT_PROFILE_WAIT:-8}"  # start-up, shader compilation and warm-up frames (longer for big volumes)
kill -0 $pid 2>/dev/null || { echo "jit_profile: lucent bench ended early" >&2; exit 1; }
perf record -F 4000 -p $pid -o "$out/perf.data" -- sleep 8 >/dev/null 2>&1
perf script -i "$out/perf.data" -F ip 2>/dev/null | awk '{print $1}' | sort | uniq -c |
    sort -rn >"$out/ips.txt"
# The hottest run of JIT addresses (anonymous executable memory), from its page on.
read -r lo hi < <(python3 - "$out/ips.txt" <<'EOF'
import sys
ips = [(int(c), int(a, 16)) for c, a in (l.split() for l in open(sys.argv[1]))]
jit = sorted((a, c) for c, a in ips if 0x7f0000000000 <= a < 0x800000000000)
runs = []
for a, c in jit:
    if runs and a - runs[-1][1] < 0x10000:
        runs[-1][1] = a
        runs[-1][2] += c
    else:
        runs.append([a, a, c])
if not runs:
    sys.exit("jit_profile: no samples in JIT code")
r = max(runs, key=lambda r: r[2])
print("0x%x 0x%x" % (r[0] & ~0xfff, r[1] + 0x40))
EOF
)
gdb -p $pid -batch -ex "dump binary memory $out/jit.bin $lo $hi" >/dev/null 2>&1 || true
[ -s "$out/jit.bin" ] || { echo "jit_profile: gdb could not read $lo-$hi of process $pid" >&2; exit 1; }
objdump -D -b binary -m i386:x86-64 --adjust-vma=$lo "$out/jit.bin" >"$out/jit.asm"
python3 - "$out" <<'EOF'
import re, sys
out = sys.argv[1]
counts = {int(a, 16): int(c) for c, a in (l.split() for l in open(out + "/ips.txt"))}
rows = []
for line in open(out + "/jit.asm"):
    m = re.match(r"\s*([0-9a-f]+):\s+(?:[0-9a-f]{2} )+\s*(.*)", line)
    if m:
        a = int(m.group(1), 16)
        rows.append((counts.get(a, 0), a, m.group(2).strip()))
total = sum(c for c, _, _ in rows) or 1
with open(out + "/annotated.txt", "w") as f:
    for c, a, text in rows:
        f.write("%6d %x %s\n" % (c, a, text))
# Functions end at a ret; the shader is the first and largest.
funcs, start, n, samples = [], None, 0, 0
for c, a, text in rows:
    start = a if start is None else start
    n += 1
    samples += c
    if text.startswith("ret"):
        funcs.append((start, n, samples))
        start, n, samples = None, 0, 0
if start is not None:
    funcs.append((start, n, samples))
with open(out + "/functions.txt", "w") as f:
    for s, n, c in funcs:
        if c:
            line = "function at %x: %d instructions, %.1f %% of the samples" % (s, n, 100.0 * c / total)
            f.write(line + "\n")
            print(line)
print("hottest instructions (a sample lands on the instruction after the one it waits for):")
for c, a, text in sorted(rows, reverse=True)[:12]:
    print("  %5.1f %%  %x  %s" % (100.0 * c / total, a, text))
print("written: %s/annotated.txt, %s/functions.txt" % (out, out))
EOF

"""Shared pieces of the table scripts (shadow_table.py, raytrace_table.py, vtk_compare.py,
floor_compare.py): the machine's description and one `lucent bench` run as parsed JSON."""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def bench(lucent, network, size, frames, *extra, env=None):
    """`lucent bench NETWORK --json --size SIZE --frames FRAMES --warmup 1 EXTRA...`: the
    configs (exits naming the network when one of them failed; prints their warnings to
    stderr) and the renderer. `env`: the
    environment of the run (default: this process's)."""
    cmd = [lucent, "bench", network, "--json", "--size", size, "--frames", str(frames),
           "--warmup", "1", *extra]
    out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True,
                                    env=env).stdout)
    for c in out["configs"]:
        if "error" in c:
            sys.exit(f"{network}: {c['error']}")
        # A warning (a ray past llvmpipe's loop limit, say) means the frames timed are not the
        # whole image's: the table's reader must hear of it.
        for w in c.get("warnings", []):
            print(f"{os.path.basename(network)} {c['values']}: warning: {w}", file=sys.stderr)
    return out["configs"], out["renderer"]


def parser(doc, out):
    """The options every table script has: --lucent, --frames (default 5) and --out (default
    `out`, relative to the repository)."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lucent", default=os.path.join(ROOT, "build", "bin", "lucent"))
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, out))
    return ap


def add_volume_option(ap, what="a volume file"):
    """--volume FILE: `what` in place of the networks' MRI (volume_of, volume_set)."""
    ap.add_argument("--volume", help=f"{what} in place of the networks' MRI")


def volume_of(a, script):
    """The --volume file as an absolute path, or None; exits naming `script` where it is missing."""
    if not a.volume:
        return None
    if not os.path.isfile(a.volume):
        sys.exit(f"{script}: --volume {a.volume}: no such file")
    return os.path.abspath(a.volume)


def volume_set(volume):
    """The `lucent run`/`lucent bench` options that load `volume` (None: none)."""
    return ["--set", f"source.file={volume}"] if volume else []


def machine(renderer, load, extra=""):
    """The "Machine: ..." line of a table: CPU, cores, GL renderer, date, load when it started."""
    return (f"Machine: {cpu_model()}, {os.cpu_count()} cores, {renderer}; {extra}"
            f"{datetime.date.today().isoformat()}; load average {load:.1f} when it started")

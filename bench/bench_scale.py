#!/usr/bin/env python3
"""`make bench-scale`: how load time, memory and vectors/s grow from 10^3 to 10^7 gates.

For each size G (--sizes, default 1e3 1e4 1e5 1e6 1e7), bench/gen_scale.py writes a generated
combinational .bench netlist of G gates (and, with --seq, one with a DFF on every 16th gate),
then the scale_load executable (bench/scale_load.cpp) loads it and prints: load time
(load_netlist: map the file, parse it, build the Network), gates loaded per second (target
>= 10^6), resident memory per gate after loading, nets counted in (target <= 100 bytes), the same
with the scalar engine built, and scalar and parallel vectors per second on random vectors. The
median of --repeat runs of each figure goes into the generated report (--out, default
bench/results-scale.md), with the machine, the versions and the command. Python 3 standard
library only.
"""

import argparse
import datetime
import json
import os
import platform
import shlex
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_engines import version_of  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def cpu_model():
    try:
        return next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                    if l.startswith("model name"))
    except (OSError, StopIteration):
        return "?"


def huge_pages():
    """The kernel's transparent huge page mode (the builder asks for them with madvise)."""
    try:
        return open("/sys/kernel/mm/transparent_hugepage/enabled").read().strip()
    except OSError:
        return "?"


def build_type(exe):
    """CMAKE_BUILD_TYPE and CMAKE_CXX_FLAGS of the build tree that holds exe."""
    cache = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(exe))), "CMakeCache.txt")
    found = {}
    try:
        for line in open(cache):
            for key in ("CMAKE_BUILD_TYPE", "CMAKE_CXX_FLAGS"):
                if line.startswith(key + ":"):
                    found[key] = line.split("=", 1)[1].strip()
    except OSError:
        return "build type ?"
    return "%s, CXXFLAGS '%s'" % (found.get("CMAKE_BUILD_TYPE", "?"),
                                  found.get("CMAKE_CXX_FLAGS", ""))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scale-load", default=os.path.join(ROOT, "build-release", "bin",
                                                         "scale_load"))
    ap.add_argument("--sizes", default="1000,10000,100000,1000000,10000000")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seq", action="store_true", help="also sequential netlists (DFFs)")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results-scale.md"))
    ap.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"),
                                                   "mvlsim-bench-scale"))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    started = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    load_start = " ".join(open("/proc/loadavg").read().split()[:3])
    rows = []
    for kind in (["comb", "seq"] if a.seq else ["comb"]):
        for g in [int(float(s)) for s in a.sizes.split(",")]:
            path = os.path.join(a.work, "%s%d.bench" % (kind, g))
            gen = [sys.executable, os.path.join(ROOT, "bench", "gen_scale.py"), str(g), "-o", path]
            if kind == "seq":
                gen += ["--dffs", "16"]
            if not os.path.exists(path):
                print("generating %s" % path, file=sys.stderr, flush=True)
                subprocess.run(gen, check=True)
            # fewer vectors on the big ones, so that a run stays within seconds
            vectors = max(64, min(65536, 10**8 // g))
            scalar = max(2, min(1000, 10**7 // g))
            runs = []
            for _ in range(a.repeat):
                r = subprocess.run([a.scale_load, path, "--vectors", str(vectors),
                                    "--scalar-vectors", str(scalar)],
                                   stdout=subprocess.PIPE, text=True, check=True)
                runs.append(json.loads(r.stdout))
            med = {k: statistics.median(r[k] for r in runs)
                   for k in runs[0] if isinstance(runs[0][k], (int, float))}
            med["kind"], med["size"] = kind, g
            rows.append(med)
            print("%s %d: load %.3f s, %.3g gates/s (%.3g per CPU s), %.1f B/gate (network "
                  "%.1f, with the scalar engine %.1f), scalar %.3g vec/s, parallel %.3g vec/s" % (
                      kind, g, med["load_s"], med["gates_per_s"], med["gates_per_cpu_s"],
                      med["bytes_per_gate"], med["network_bytes_per_gate"],
                      med["scalar_bytes_per_gate"], med["scalar_vec_per_s"],
                      med["parallel_vec_per_s"]),
                  file=sys.stderr, flush=True)
    load_end = " ".join(open("/proc/loadavg").read().split()[:3])
    lines = ["# Scale: generated netlists from 10^3 to 10^7 gates", "",
             "Generated by `bench/bench_scale.py` (`make bench-scale`, see bench/README.md); do "
             "not edit by hand.", "",
             "- date: %s" % started,
             "- machine: %s, nproc %d, %s; load average %s at the start, %s at the end; "
             "transparent huge pages: %s" % (platform.platform(), os.cpu_count() or 0, cpu_model(),
                                            load_start, load_end, huge_pages()),
             "- mvlsim: source %s; %s (%s)" % (
                 version_of(["git", "-C", ROOT, "describe", "--always", "--dirty"]),
                 os.path.relpath(a.scale_load, ROOT), build_type(a.scale_load)),
             "- g++: %s" % version_of(["g++", "--version"]),
             "- command (in %s): `%s`" % (ROOT, shlex.join([os.path.relpath(sys.argv[0], ROOT)]
                                                           + sys.argv[1:])),
             "",
             "load = `load_netlist`: map the .bench file, parse it, build the Network; wall "
             "clock, and gates/CPU s over the process's CPU time for it (which a shared machine "
             "does not inflate). B/gate = resident set after loading minus before, the file "
             "unmapped, over the gates, nets included (every net is a variable): what the process "
             "holds, freed heap pages that glibc keeps included; network B/gate = the same after "
             "malloc_trim; + scalar B/gate = B/gate plus the growth of the resident set while the "
             "scalar engine (levelized trace, its structure, the Simulator) is built and run; "
             "engine heap B/gate = what the scalar engine alone has allocated (mallinfo2) with "
             "the Simulator alive. scalar = levelized trace (mvlsim run's default), tact after "
             "tact; parallel = 64 x L vectors per sweep (sequential: 64 streams); setup = the "
             "trace and Simulator built. vec/s on random vectors; gate-vec/s = vec/s x gates. "
             "Medians of %d runs. Targets (issue 6): >= 10^6 gates/s loaded, <= 100 B/gate." %
             a.repeat, "",
             "| kind | gates | flops | variables | load s | ns/gate | gates/s | gates/CPU s "
             "| B/gate | network B/gate | + scalar B/gate | engine heap B/gate | peak RSS MB "
             "| scalar setup s | scalar vec/s | scalar gate-vec/s | parallel vec/s "
             "| parallel gate-vec/s |",
             "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|"]
    for r in rows:
        lines.append("| %s | %d | %d | %d | %.4f | %.0f | %.3g | %.3g | %.1f | %.1f | %.1f | %.1f "
                     "| %.1f | %.3f | %.3g | %.3g | %.3g | %.3g |"
                     % (r["kind"], r["gates"], r["flops"], r["vars"], r["load_s"],
                        1e9 * r["load_s"] / r["gates"], r["gates_per_s"], r["gates_per_cpu_s"],
                        r["bytes_per_gate"], r["network_bytes_per_gate"],
                        r["scalar_bytes_per_gate"], r["scalar_engine_heap_bytes_per_gate"],
                        r["peak_kb"] / 1024.0, r["scalar_setup_s"], r["scalar_vec_per_s"],
                        r["scalar_vec_per_s"] * r["gates"], r["parallel_vec_per_s"],
                        r["parallel_vec_per_s"] * r["gates"]))
    text = "\n".join(lines) + "\n"
    with open(a.out, "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

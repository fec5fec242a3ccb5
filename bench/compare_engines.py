#!/usr/bin/env python3
"""`make bench`: mvlsim's scalar and parallel engines beside Icarus Verilog and Verilator, in one run.

For every circuit of ../shared/peers/expected_checksums.csv (or --circuits), with the peers'
stimulus (../shared/peers/gen_stim.py, SHA-256 checked against the csv) and checksum:

  scalar    `mvlsim run C.bench --stimulus stim.txt --checksum --json --passes K [--method M]`;
            CPU time (user + sys, wait4) of that run minus that of a --tacts 1 run, over K x N - 1
            vectors (the peers' start-up subtraction, ../shared/peers/README.md "Timing method";
            K passes, each from reset, so that the difference is at least --min-sec and not the
            few milliseconds of one pass of a small circuit, as the testbench's +PASSES).
  parallel  `mvlsim run ... --engine parallel --passes K --json`: the engine's own CPU time of
            the vector loop (sim_cpu_s, CLOCK_PROCESS_CPUTIME_ID), K passes so that it runs for
            at least --min-sec, exactly as the peers time Verilator through vmain.cpp.
            Combinational circuits: the N vectors, 64 x L per word. Sequential circuits: also
            --streams S on a stimulus of S x N lines (gen_stim.py -n S*N, same seed): stream 0
            is the peers' stimulus, so its checksum must be the csv's; the rate counts S x N
            cycles.
  icarus    `vvp -n sim.vvp +PASSES=K` against `+N=1`, start-up subtracted (as run_peers.sh),
            over K x N - 1 vectors, K so that the difference is at least --min-sec (run_peers.sh
            runs one pass: 0.1 s for c432, within the start-up's jitter).
  verilator `verilator --cc --exe --build -O3` with ../shared/peers/vmain.cpp (as run_peers.sh
            "vc"), its own timing of the vector loop (SIMCPU over PASSES).

Every figure is the median of --repeat rounds, each round measuring every circuit in turn. Every
checksum is compared with the csv's; a mismatch makes the exit status 1 (the figures are still
reported). The report (--out, default bench/results.md) is generated,
never edited: date, machine, versions, command, the table with the ratios the issue asks for.
--callgrind adds the instruction counts (valgrind --tool=callgrind) of one scalar and one
parallel run of each circuit minus their --tacts 1 runs, per vector: a stable second measure.
Python 3 standard library only; the peer scripts are called from ../shared/peers.
"""

import argparse
import csv
import datetime
import hashlib
import json
import os
import platform
import re
import shlex
import shutil
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shared", default=os.environ.get("MVLSIM_SHARED",
                                                       os.path.join(ROOT, "..", "shared")))
    ap.add_argument("--mvlsim", default=os.path.join(ROOT, "build-release", "bin", "mvlsim"))
    ap.add_argument("--circuits", help="comma-separated subset [every csv circuit]")
    ap.add_argument("--repeat", type=int, default=5,
                    help="rounds over every circuit; each figure is the median of its rounds [5]")
    ap.add_argument("--streams", type=int, default=64,
                    help="parallel streams for the sequential circuits [64]")
    ap.add_argument("--method", default="", help="scalar trace (--method), [mvlsim's default]")
    ap.add_argument("--min-sec", type=float, default=0.5,
                    help="CPU seconds a scalar, parallel or Verilator measurement runs for [0.5]")
    ap.add_argument("--no-verilator", action="store_true")
    ap.add_argument("--no-icarus", action="store_true")
    ap.add_argument("--callgrind", action="store_true", help="add callgrind instruction counts")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results.md"))
    ap.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"),
                                                   "mvlsim-bench"))
    return ap.parse_args()


def run_timed(cmd, cwd, stem):
    with open(stem + ".out", "wb") as out, open(stem + ".err", "wb") as err:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=err)
        _, status, ru = os.wait4(p.pid, 0)
        rc = os.waitstatus_to_exitcode(status)
    with open(stem + ".out", errors="replace") as f:
        return ru.ru_utime + ru.ru_stime, rc, f.read()


def run_checked(cmd, cwd):
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s failed (rc=%d): %s" % (shlex.join(cmd), r.returncode,
                                                        r.stderr.strip()[-2000:]))
    return r.stdout


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def peer_checksum(text):
    m = re.search(r"CHECKSUM ([0-9a-fA-F]{16}) VECTORS (\d+)", text)
    return (m.group(1).lower(), int(m.group(2))) if m else (None, None)


def version_of(cmd):
    try:
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        return r.stdout.strip().splitlines()[0] if r.stdout.strip() else "?"
    except OSError:
        return "absent"


def sig3(x):
    return "-" if x is None else "%.3g" % x


class Circuit:
    def __init__(self, a, row):
        self.a, self.row = a, row
        self.c = row["circuit"]
        self.n = int(row["N"])
        self.gates = int(row["gates"])
        self.seq = int(row["flops"]) > 0
        self.d = os.path.join(a.work, self.c)
        self.errors = []
        self.broken = False  # a step failed: no further rounds
        self.samples = {}    # tool -> the rate of each round
        self.rounds = []     # per round: tool -> its rate in that round
        self.rate = {}       # tool -> vectors (cycles) per second: the median
        self.checks = {}     # tool -> checksum equal
        self.instr = {}      # tool -> callgrind instructions per vector

    def prepare(self):
        a, row, d = self.a, self.row, self.d
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        peers = os.path.join(a.shared, "peers")
        with open(os.path.join(a.shared, "netlists", row["bench"]), "rb") as f:
            data = f.read().replace(b"\r", b"")
        with open(os.path.join(d, self.c + ".bench"), "wb") as f:
            f.write(data)
        if hashlib.sha256(data).hexdigest() != row["bench_sha256_lf"]:
            raise RuntimeError("%s: SHA-256 differs from the csv's" % row["bench"])
        py = sys.executable
        run_checked([py, os.path.join(peers, "gen_stim.py"), self.c + ".bench", "-n", str(self.n),
                     "--seed", row["seed"], "-o", "stim.txt", "--meta", "stim.json"], d)
        if sha256_file(os.path.join(d, "stim.txt")) != row["stimulus_sha256"]:
            raise RuntimeError("stimulus SHA-256 differs from the csv's")
        if self.seq:
            run_checked([py, os.path.join(peers, "gen_stim.py"), self.c + ".bench", "-n",
                         str(self.n * a.streams), "--seed", row["seed"], "-o", "streams.txt",
                         "--meta", "streams.json"], d)
        if not a.no_icarus:
            run_checked([py, os.path.join(peers, "bench2v.py"), self.c + ".bench", "-o",
                         self.c + ".v"], d)
            run_checked([py, os.path.join(peers, "gen_tb.py"), self.c + ".bench", "-n",
                         str(self.n), "-o", "tb.v"], d)
            run_checked(["iverilog", "-g2005", "-o", "sim.vvp", "tb.v", self.c + ".v"], d)
        if not a.no_verilator:
            if not os.path.exists(os.path.join(d, self.c + ".v")):
                run_checked([py, os.path.join(peers, "bench2v.py"), self.c + ".bench", "-o",
                             self.c + ".v"], d)
            meta = json.load(open(os.path.join(d, "stim.json")))
            run_checked(["verilator", "--cc", "--exe", "--build", "-O3", "-Wno-fatal",
                         "-MAKEFLAGS", "OPT_FAST=-O3 OPT_GLOBAL=-O3", "-j", "2",
                         "--top-module", self.c, "--prefix", "Vdut", "-Mdir", "vcc", "-CFLAGS",
                         "-DNI=%d -DNO=%d -DSEQ=%d" % (meta["n_inputs"], meta["n_outputs"],
                                                       int(self.seq)),
                         "-o", "vdut", self.c + ".v", os.path.join(peers, "vmain.cpp")], d)

    def check(self, tool, got, want=None):
        want = want or self.row["checksum"].lower()
        ok = got == want
        self.checks[tool] = self.checks.get(tool, True) and ok
        error = "%s: checksum %s, expected %s" % (tool, got, want)
        if not ok and error not in self.errors:  # once, not once per round
            self.errors.append(error)

    def scalar_cmd(self):
        cmd = [self.a.mvlsim, "run", self.c + ".bench", "--stimulus", "stim.txt", "--checksum",
               "--json", "--engine", "scalar"]
        return cmd + (["--method", self.a.method] if self.a.method else [])

    def measure_scalar(self, r):
        start, _, _ = run_timed(self.scalar_cmd() + ["--tacts", "1"], self.d,
                                os.path.join(self.d, "sc1_%d" % r))
        probe, rc, text = run_timed(self.scalar_cmd(), self.d, os.path.join(self.d, "sc_%d" % r))
        if rc != 0:
            raise RuntimeError("scalar run failed, see %s/sc_%d.err" % (self.d, r))
        self.check("scalar", json.loads(text).get("checksum"))
        passes = max(1, int(self.a.min_sec / max(probe - start, 1e-3)) + 1)
        if passes > 1:
            probe, rc, text = run_timed(self.scalar_cmd() + ["--passes", str(passes)], self.d,
                                        os.path.join(self.d, "scp_%d" % r))
            if rc != 0:
                raise RuntimeError("scalar run failed, see %s/scp_%d.err" % (self.d, r))
            self.check("scalar", json.loads(text).get("checksum"))
        return (passes * self.n - 1) / (probe - start) if probe > start else None

    def parallel(self, streams, passes, stem):
        stim = "streams.txt" if streams > 1 else "stim.txt"
        cmd = [self.a.mvlsim, "run", self.c + ".bench", "--stimulus", stim, "--checksum",
               "--json", "--engine", "parallel", "--passes", str(passes)]
        if streams > 1:
            cmd += ["--streams", str(streams)]
        _, rc, text = run_timed(cmd, self.d, os.path.join(self.d, stem))
        if rc != 0:
            raise RuntimeError("parallel run failed, see %s/%s.err" % (self.d, stem))
        return json.loads(text)

    def measure_parallel(self, streams, r):
        tool = "parallel" if streams == 1 else "parallel_streams"
        j = self.parallel(streams, 1, "%s_probe_%d" % (tool, r))
        passes = max(1, int(self.a.min_sec / max(j["sim_cpu_s"], 1e-6)) + 1)
        j = self.parallel(streams, passes, "%s_%d" % (tool, r))
        self.check(tool, j["checksum"] if streams == 1 else j["checksums"][0])
        return streams * self.n * passes / j["sim_cpu_s"]

    def measure_icarus(self, r):
        start, _, _ = run_timed(["vvp", "-n", "sim.vvp", "+N=1"], self.d,
                                os.path.join(self.d, "iv1_%d" % r))
        passes = 1
        while True:
            full, rc, text = run_timed(["vvp", "-n", "sim.vvp", "+PASSES=%d" % passes], self.d,
                                       os.path.join(self.d, "iv_%d" % r))
            if rc != 0:
                raise RuntimeError("vvp failed")
            self.check("icarus", peer_checksum(text)[0])
            if passes > 1 or full - start >= self.a.min_sec:
                break
            passes = int(self.a.min_sec / max(full - start, 1e-3)) + 1
        return (passes * self.n - 1) / (full - start) if full > start else None

    def measure_verilator(self, r):
        _, rc, text = run_timed(["./vcc/vdut", "stim.txt", "-1", str(self.a.min_sec)], self.d,
                                os.path.join(self.d, "vc_%d" % r))
        if rc != 0:
            raise RuntimeError("vdut failed")
        self.check("verilator", peer_checksum(text)[0])
        m = re.search(r"SIMCPU ([0-9.]+)", text)  # CPU s of one pass (mean over the passes)
        return self.n / float(m.group(1))

    def callgrind(self, tool):
        base = self.scalar_cmd() if tool == "scalar" else [
            self.a.mvlsim, "run", self.c + ".bench", "--stimulus", "stim.txt", "--checksum",
            "--engine", "parallel"]
        counts = []
        for extra in ([], ["--tacts", "1"]):
            out = os.path.join(self.d, "cg_%s%s.out" % (tool, "1" if extra else ""))
            r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out]
                               + base + extra, cwd=self.d, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
            m = re.search(r"Collected : (\d+)", r.stderr)
            counts.append(int(m.group(1)) if m else None)
        if None not in counts:
            self.instr[tool] = (counts[0] - counts[1]) / (self.n - 1)

    def tools(self):
        a = self.a
        tools = [("scalar", self.measure_scalar), ("parallel", lambda r: self.measure_parallel(1, r))]
        if self.seq:
            tools.append(("parallel_streams", lambda r: self.measure_parallel(a.streams, r)))
        if not a.no_icarus:
            tools.append(("icarus", self.measure_icarus))
        if not a.no_verilator:
            tools.append(("verilator", self.measure_verilator))
        return tools

    def measure_round(self, r):
        self.rounds.append({})
        for t, f in self.tools():  # interleaved, so that a change of load hits every tool
            v = f(r)
            if v is not None:
                self.samples.setdefault(t, []).append(v)
                self.rounds[-1][t] = v

    def paired(self, x, y):
        """The ratio x / y of each round that measured both, back to back."""
        return [r[x] / r[y] for r in self.rounds if x in r and y in r]

    def finish(self):
        for t, _ in self.tools():
            self.rate[t] = statistics.median(self.samples[t]) if self.samples.get(t) else None
        if self.a.callgrind and shutil.which("valgrind"):
            for t in ("scalar", "parallel"):
                self.callgrind(t)


def ratio(x, y):
    return "-" if x is None or y is None else "%.2f" % (x / y)


def paired_ratio(ratios):
    if not ratios:
        return "-"
    return "%.2f (%.2f - %.2f)" % (statistics.median(ratios), min(ratios), max(ratios))


def rate_range(samples):
    return "%s - %s" % (sig3(min(samples)), sig3(max(samples))) if samples else "-"


def report(a, circuits, started, loads):
    lines = ["# mvlsim engines beside Icarus Verilog and Verilator", "",
             "Generated by `bench/compare_engines.py` (`make bench`, see bench/README.md); do not "
             "edit by hand.", ""]
    cpu = "?"
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                   if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    lines += [
        "- date: %s" % started,
        "- machine: %s, nproc %d, %s; load average %s at the start, %s at the end"
        % (platform.platform(), os.cpu_count() or 0, cpu, loads[0], loads[1]),
        "- mvlsim: %s (%s)" % (version_of([a.mvlsim, "--version"]), os.path.relpath(a.mvlsim, ROOT)),
        "- iverilog: %s" % version_of(["iverilog", "-V"]),
        "- verilator: %s" % version_of(["verilator", "--version"]),
        "- g++: %s" % version_of(["g++", "--version"]),
        "- command (in %s): `%s`" % (ROOT, shlex.join([os.path.relpath(sys.argv[0], ROOT)]
                                                       + sys.argv[1:])),
        "",
        "vec/s: Icarus and scalar = (K x N - 1) / (CPU s of a run of K passes of the N vectors "
        "- CPU s of a 1-vector run), K so that the difference is at least %.1f s (Icarus "
        "+PASSES=K, continuing; mvlsim --passes K, each from reset); parallel and Verilator = "
        "vectors / the CPU s of their own timed vector loop, repeated for at least %.1f s "
        "(Verilator's vmain.cpp; mvlsim --passes). "
        "Sequential circuits, parallel x%d: %d independent streams of N cycles at once, cycles/s "
        "of all of them (stream 0 is the peers' stimulus). Medians of %d rounds, each over every "
        "circuit. "
        "Targets (issue 6): scalar >= 30 x Icarus (100 x on c6288, c7552); parallel >= 3 x "
        "Verilator on the combinational circuits (5 x on c6288)."
        % (a.min_sec, a.min_sec, a.streams, a.streams, a.repeat),
        "",
        "| circuit | kind | gates | N | scalar vec/s | parallel vec/s | parallel x%d cyc/s "
        "| Icarus vec/s | Verilator vec/s | scalar / Icarus | parallel / Verilator "
        "| parallel x%d / Verilator | checksums equal |" % (a.streams, a.streams),
        "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|",
    ]
    for c in circuits:
        r = c.rate
        lines.append("| %s | %s | %d | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            c.c, "seq" if c.seq else "comb", c.gates, c.n, sig3(r.get("scalar")),
            sig3(r.get("parallel")), sig3(r.get("parallel_streams")), sig3(r.get("icarus")),
            sig3(r.get("verilator")), ratio(r.get("scalar"), r.get("icarus")),
            ratio(r.get("parallel"), r.get("verilator")),
            ratio(r.get("parallel_streams"), r.get("verilator")),
            "yes" if c.checks and all(c.checks.values()) and not c.errors else
            "NO: " + "; ".join(c.errors)))
    # The medians hide how far apart the rounds were; on a shared machine that is the error bar.
    lines += ["", "Range of the %d rounds (lowest - highest rate), for the spread behind each "
              "median:" % a.repeat, "",
              "| circuit | scalar | parallel | parallel x%d | Icarus | Verilator |" % a.streams,
              "|---|--:|--:|--:|--:|--:|"]
    for c in circuits:
        lines.append("| %s | %s |" % (c.c, " | ".join(
            rate_range(c.samples.get(t)) for t in
            ("scalar", "parallel", "parallel_streams", "icarus", "verilator"))))
    # The ratio itself, round by round: how far it moves between rounds whose tools ran seconds
    # apart (a slow spell can still hit one of them and not the other).
    lines += ["", "Ratios within each round (the tools of a circuit run back to back): median "
              "(lowest - highest) of the %d rounds:" % a.repeat, "",
              "| circuit | scalar / Icarus | parallel / Verilator | parallel x%d / Verilator |"
              % a.streams, "|---|--:|--:|--:|"]
    for c in circuits:
        lines.append("| %s | %s | %s | %s |" % (
            c.c, paired_ratio(c.paired("scalar", "icarus")),
            paired_ratio(c.paired("parallel", "verilator")),
            paired_ratio(c.paired("parallel_streams", "verilator"))))
    if a.callgrind:
        lines += ["", "callgrind instructions per vector (full run minus --tacts 1, over N - 1):",
                  "", "| circuit | scalar | parallel |", "|---|--:|--:|"]
        for c in circuits:
            lines.append("| %s | %s | %s |" % (c.c, sig3(c.instr.get("scalar")),
                                                sig3(c.instr.get("parallel"))))
    return "\n".join(lines) + "\n"


def main():
    a = parse_args()
    peers = os.path.join(a.shared, "peers")
    if not os.path.isdir(peers):
        log("no %s: the comparison needs the project's shared/ folder; nothing done" % peers)
        return 0
    if not os.path.exists(a.mvlsim):
        log("no mvlsim binary at %s" % a.mvlsim)
        return 2
    for tool, off in (("iverilog", a.no_icarus), ("verilator", a.no_verilator)):
        if not off and not shutil.which(tool):
            log("missing tool %s (apt-get install -y %s)" % (tool, tool))
            return 2
    a.mvlsim = os.path.abspath(a.mvlsim)
    with open(os.path.join(peers, "expected_checksums.csv")) as f:
        rows = list(csv.DictReader(f))
    if a.circuits:
        want = a.circuits.split(",")
        unknown = [c for c in want if c not in {r["circuit"] for r in rows}]
        if unknown:
            log("unknown circuits: %s" % ", ".join(unknown))
            return 2
        rows = [r for r in rows if r["circuit"] in want]
    started = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    load0 = " ".join(open("/proc/loadavg").read().split()[:3])
    circuits = []
    status = 0
    for row in rows:
        c = Circuit(a, row)
        log("=== %s: prepare" % c.c)
        try:
            c.prepare()
        except (RuntimeError, OSError, KeyError, ValueError) as e:
            c.errors.append(str(e))
            c.broken = True
        circuits.append(c)
    # Round after round over every circuit: a slow spell of a shared machine (minutes, slowing one
    # tool and not another) then spoils one sample of a circuit, not its median.
    for r in range(a.repeat):
        for c in circuits:
            if c.broken:
                continue
            log("=== %s: round %d of %d" % (c.c, r + 1, a.repeat))
            try:
                c.measure_round(r)
            except (RuntimeError, OSError, KeyError, ValueError) as e:
                c.errors.append(str(e))
                c.broken = True
    for c in circuits:
        if not c.broken:
            c.finish()
        if c.errors:
            status = 1
            log("%s: %s" % (c.c, "; ".join(c.errors)))
        log("%s: %s" % (c.c, ", ".join("%s %s" % (t, sig3(v)) for t, v in c.rate.items())))
    load1 = " ".join(open("/proc/loadavg").read().split()[:3])
    text = report(a, circuits, started, (load0, load1))
    with open(a.out, "w") as f:
        f.write(text)
    print(text)
    return status


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Write a generated ISCAS .bench netlist of G gates, for the scale benchmark (bench_scale.py).

The netlist is combinational and acyclic, with ISCAS-like statistics: 64 inputs, gates in
levels of `width` gates (default sqrt(G), at least 64), each gate reading two nets (NOT and BUF
one) drawn from the previous level, with probability 1/8 from any earlier net instead; gate
types AND NAND OR NOR XOR XNOR NOT BUF with weights 3 3 3 3 1 1 2 1. The outputs are the gates of
the last level (at most 256 of them). Deterministic: the same G, width and seed give the same
file (Python's random.Random(seed)). Nets are named G<n>.

usage: gen_scale.py GATES [-o FILE] [--width W] [--seed S] [--dffs D]
  --dffs D   also D flip-flops: every D-th gate of a level feeds a DFF whose output is an input
             of the next level (named G<n> too), so the netlist becomes sequential
"""

import argparse
import math
import random
import sys

TYPES = ["AND", "NAND", "OR", "NOR", "XOR", "XNOR", "NOT", "BUF"]
WEIGHTS = [3, 3, 3, 3, 1, 1, 2, 1]
N_INPUTS = 64


def generate(gates, width, seed, dffs, out):
    rng = random.Random(seed)
    cum = []
    total = 0
    for w in WEIGHTS:
        total += w
        cum.append(total)
    kinds = []
    for _ in range(1024):
        r = rng.randrange(total)
        kinds.append(next(i for i, c in enumerate(cum) if r < c))
    write = out.write
    for i in range(N_INPUTS):
        write("INPUT(G%d)\n" % i)
    n = N_INPUTS           # next net number
    prev_lo, prev_hi = 0, N_INPUTS   # nets of the previous level
    made = 0
    last_level = []
    pending_outputs = []
    lines = []
    ff = 0
    while made < gates:
        level = min(width, gates - made)
        lo = n
        chunk = []
        for k in range(level):
            t = kinds[(made + k) & 1023]
            span = prev_hi - prev_lo
            a = prev_lo + int(rng.random() * span)
            if rng.random() < 0.125:
                a = int(rng.random() * n)
            if TYPES[t] in ("NOT", "BUF"):
                chunk.append("G%d = %s(G%d)\n" % (n, TYPES[t], a))
            else:
                b = prev_lo + int(rng.random() * span)
                if rng.random() < 0.125:
                    b = int(rng.random() * n)
                chunk.append("G%d = %s(G%d, G%d)\n" % (n, TYPES[t], a, b))
            n += 1
        made += level
        lines.append("".join(chunk))
        if dffs:
            # every dffs-th gate of the level is latched; the flop's output joins the level
            for g in list(range(lo, n, dffs)):
                lines.append("G%d = DFF(G%d)\n" % (n, g))
                n += 1
                ff += 1
        prev_lo, prev_hi = lo, n
        last_level = list(range(lo, n))
        if len(lines) > 256:
            pending_outputs.append("".join(lines))
            lines = []
            write(pending_outputs.pop())
    outs = last_level[-256:]
    for g in outs:
        write("OUTPUT(G%d)\n" % g)
    write("".join(lines))
    return n - N_INPUTS, ff


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("gates", type=int)
    ap.add_argument("-o", "--output", help="output file [stdout]")
    ap.add_argument("--width", type=int, help="gates per level [max(64, sqrt(G))]")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--dffs", type=int, default=0)
    a = ap.parse_args()
    if a.gates < 1:
        ap.error("GATES must be at least 1")
    width = a.width or max(64, int(math.isqrt(a.gates)))
    out = open(a.output, "w") if a.output else sys.stdout
    with out:
        generate(a.gates, width, a.seed, a.dffs, out)


if __name__ == "__main__":
    main()

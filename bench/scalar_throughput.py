#!/usr/bin/env python3
"""Quick ratio check of `mvlsim run --method levelized` against Icarus Verilog, same run.

Reuses bench/iscas_throughput.py (preparation, the same stimulus, checksums checked against
../shared/peers/expected_checksums.csv, CPU time of the full run minus that of a 1-vector run,
median of --repeat) with only the tools "levelized" and "icarus", and prints one line per circuit:
vec/s of both and their ratio. Usage:
    python3 bench/scalar_throughput.py --mvlsim build-release/bin/mvlsim [--circuits c432,c6288]
        [--repeat 3] [--n N]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import iscas_throughput as it  # noqa: E402

it.TOOLS = [("levelized", "mvlsim levelized"), ("icarus", "Icarus")]


def main():
    sys.argv += ["--out", os.devnull]
    a = it.parse_args()
    import csv
    expected_csv = os.path.join(a.shared, "peers", "expected_checksums.csv")
    with open(expected_csv, newline="") as f:
        rows = {r["circuit"]: r for r in csv.DictReader(f)}
    names = [c.strip() for c in a.circuits.split(",")] if a.circuits else list(rows)
    a.mvlsim = os.path.abspath(a.mvlsim)
    os.makedirs(a.work, exist_ok=True)
    bad = 0
    print("circuit,n,levelized_vec_per_s,icarus_vec_per_s,ratio,evals_per_vector,checksum_ok")
    for c in names:
        n = a.n if a.n is not None else int(rows[c]["N"])
        r = it.measure_circuit(a, rows[c], n)
        lv = r["tools"].get("levelized", {}).get("vec_per_s")
        iv = r["tools"].get("icarus", {}).get("vec_per_s")
        ev = r["tools"].get("levelized", {}).get("evals_per_vector", 0)
        ok = not r["errors"]
        bad += not ok
        print("%s,%d,%s,%s,%s,%.0f,%s" % (c, n, it.sig3(lv), it.sig3(iv), it.ratio(lv, iv), ev,
                                          "yes" if ok else "NO " + "; ".join(r["errors"])),
              flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""bench/sleep_equivalence_zslabs.py -- where in the bed does sleeping
change Z?  For the adem-sweep runs of the given sweep directories (the
sleep-equivalence sweeps: groups of exact and sleeping runs, one row per
run in SWEEP_DIR/summary.csv), measures phi and Z with adem-analyze in
slabs of 6 r_p from 4 r_p above the substrate up (4-10, 10-16, 16-22,
22-28 r_p), for the packings of one U0, and prints per slab the mean and
standard error of each mode and their difference.  Only runs that came to
rest are used; a slab above a bed's top is left out for that bed.

    bench/sleep_equivalence_zslabs.py U0 OUT.csv SWEEP_DIR [SWEEP_DIR ...]

OUT.csv: sleep,seed,sweep,slab_lo_r_p,slab_hi_r_p,phi,Z,n_in_slab (one row
per packing and slab).  adem-analyze is taken from $ADEM_BUILD_DIR/tools
(default build/tools).  Needs python3 only.
"""

import csv
import json
import math
import os
import subprocess
import sys

SLABS = [(4, 10), (10, 16), (16, 22), (22, 28)]


def mean_se(xs):
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, float("nan")
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    u0, out_csv, dirs = float(sys.argv[1]), sys.argv[2], sys.argv[3:]
    analyze = os.path.join(os.environ.get("ADEM_BUILD_DIR", "build"), "tools",
                           "adem-analyze")
    rows = []
    for d in dirs:
        for r in csv.DictReader(open(os.path.join(d, "summary.csv"))):
            if r["status"] != "done" or r["packing"] != "1" or float(r["U0"]) != u0:
                continue
            r_p = float(r["r_p"])
            h5 = os.path.join(d, "cases", r["case"], "result.h5")
            for lo, hi in SLABS:
                p = subprocess.run([analyze, h5, "--json", "--z-lo", repr(lo * r_p),
                                    "--z-hi", repr(hi * r_p)],
                                   capture_output=True, text=True)
                if p.returncode == 1 and "no particle centre lies in the slab" in p.stderr:
                    continue   # the bed ends below this slab
                if p.returncode:
                    sys.exit("adem-analyze %s: %s" % (h5, p.stderr.strip()))
                j = json.loads(p.stdout)
                rows.append({"sleep": r["sleep"], "seed": r["seed"], "sweep": d,
                             "slab_lo_r_p": lo, "slab_hi_r_p": hi, "phi": j["phi"],
                             "Z": j["Z"], "n_in_slab": j["n_in_slab"]})
    with open(out_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print("# Z and phi by height, U0 = %g m/s: exact (sleep=0) against sleeping "
          "(sleep=1), mean +- standard error over the packings" % u0)
    print("%-12s %4s %16s %16s %18s %8s %8s" % ("slab (r_p)", "n", "Z exact",
                                                  "Z sleep", "Z sleep - exact",
                                                  "phi ex.", "phi sl."))
    for lo, hi in SLABS:
        sel = {m: [r for r in rows if r["sleep"] == m and r["slab_lo_r_p"] == lo]
               for m in ("0", "1")}
        if not sel["0"] or not sel["1"]:
            continue
        z0, se0 = mean_se([r["Z"] for r in sel["0"]])
        z1, se1 = mean_se([r["Z"] for r in sel["1"]])
        f0, _ = mean_se([r["phi"] for r in sel["0"]])
        f1, _ = mean_se([r["phi"] for r in sel["1"]])
        print("%-12s %4d %9.3f +- %.3f %9.3f +- %.3f %+10.3f +- %.3f %8.4f %8.4f" % (
            "%d-%d" % (lo, hi), min(len(sel["0"]), len(sel["1"])), z0, se0, z1, se1,
            z1 - z0, math.hypot(se0, se1), f0, f1))
    print("# command: bench/sleep_equivalence_zslabs.py %g %s %s" % (u0, out_csv,
                                                                  " ".join(dirs)))


if __name__ == "__main__":
    main()

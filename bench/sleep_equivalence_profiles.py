#!/usr/bin/env python3
"""bench/sleep_equivalence_profiles.py -- does sleeping change the profile
phi(z)?  For the adem-sweep runs of sleep_equivalence_w30.sweep (and of
sleep_equivalence_w30_U2_more.sweep, pooled), computes each packing's
profile phi(z) in bins of r_p/2 from the substrate up (adem-analyze
--profile-csv, on SWEEP_DIR/cases/CASE/result.h5), writes them as one
long table, and prints, per condition, how the mean profiles of the two
modes compare bin by bin: the bins with at least two packings of each
mode, how many of them differ by more than two combined standard errors,
and the largest difference with its two standard errors.  A bin holds a
packing only up to the top of its bed, so the top bins are averages over
fewer seeds.  Only runs that came to rest are used.

    bench/sleep_equivalence_profiles.py SWEEP_DIR [SWEEP_DIR ...] OUT.csv

OUT.csv: U0,group,seed,z_over_r_p,phi (one row per packing and bin).
adem-analyze is taken from $ADEM_BUILD_DIR/tools (default build/tools).
Needs python3 only.
"""

import csv
import math
import os
import subprocess
import sys
import tempfile


def profiles(sweep_dir, analyze):
    """(U0, group, seed, z_over_r_p, phi) of every packing of a sweep."""
    out = []
    for r in csv.DictReader(open(os.path.join(sweep_dir, "summary.csv"))):
        if r["status"] != "done" or r["packing"] != "1":
            continue
        h5 = os.path.join(sweep_dir, "cases", r["case"], "result.h5")
        with tempfile.NamedTemporaryFile(suffix=".csv") as tmp:
            subprocess.run([analyze, h5, "--z-lo-radii", "0", "--profile-csv",
                            tmp.name], check=True, stdout=subprocess.DEVNULL)
            for b in csv.DictReader(open(tmp.name)):
                out.append((float(r["U0"]), r["group"], int(r["seed"]),
                            float(b["z_mid_over_r_p"]), float(b["phi"])))
    return out


def mean_se(v):
    n = len(v)
    m = sum(v) / n
    var = sum((x - m) ** 2 for x in v) / (n - 1) if n > 1 else 0.0
    return m, math.sqrt(var / n)


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    analyze = os.path.join(os.environ.get("ADEM_BUILD_DIR", "build"), "tools",
                           "adem-analyze")
    rows, seen = [], set()
    for d in argv[1:-1]:
        for row in profiles(d, analyze):
            key = row[:4]
            if key in seen:
                raise SystemExit("%s: U0 = %g, group %s, seed %d is in an earlier sweep"
                                 % (d, row[0], row[1], row[2]))
            seen.add(key)
            rows.append(row)
    with open(argv[-1], "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["U0", "group", "seed", "z_over_r_p", "phi"])
        w.writerows(rows)
    print("%-6s %-6s %-6s %-9s %s" % ("U0", "bins", "beyond", "largest",
                                       "at z/r_p (2 se there)"))
    for U0 in sorted({r[0] for r in rows}):
        bins = sorted({r[3] for r in rows if r[0] == U0})
        compared = beyond = 0
        worst = (0.0, None, 0.0)
        for z in bins:
            val = {g: [r[4] for r in rows if r[0] == U0 and r[3] == z and r[1] == g]
                   for g in ("exact", "sleep")}
            if len(val["exact"]) < 2 or len(val["sleep"]) < 2:
                continue
            (me, se), (ms, ss) = mean_se(val["exact"]), mean_se(val["sleep"])
            diff, two_se = ms - me, 2 * math.sqrt(se * se + ss * ss)
            compared += 1
            if abs(diff) > two_se:
                beyond += 1
            if abs(diff) > abs(worst[0]):
                worst = (diff, z, two_se)
        print("%-6g %-6d %-6d %+.4f   %.2f (%.4f)" % (U0, compared, beyond, worst[0],
                                                     worst[1], worst[2]))


if __name__ == "__main__":
    main(sys.argv)

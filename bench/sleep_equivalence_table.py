#!/usr/bin/env python3
"""bench/sleep_equivalence_table.py -- is sleeping statistically the same
as exact stepping?  Reads the summary.csv of an adem-sweep run with groups
'exact' (sleep = 0) and 'sleep' (sleep = 1) over the same conditions and
seeds (bench/sleep_equivalence_w30.sweep) and prints, per condition, the
means and standard errors of phi and Z under both, their difference, and
whether it is within two combined standard errors and within the
tolerances 0.005 (phi) and 0.05 (Z); and the same for each P(Z = k).
Only runs that came to rest are used.  Also writes the table as CSV.

    bench/sleep_equivalence_table.py [GROUP:]SWEEP_DIR/summary.csv [...] OUT.csv

Several summaries (for example more seeds of some conditions, from a
second sweep) are pooled; a (group, condition, seed) found twice is an
error.  GROUP: before a summary takes only that group's rows from it
(exact:old/summary.csv: the exact runs of a sweep whose sleeping runs
were made again elsewhere).

Needs python3 only.
"""

import csv
import math
import sys

TOL = {"phi": 0.005, "Z": 0.05}


def mean_se(v):
    n = len(v)
    m = sum(v) / n
    var = sum((x - m) ** 2 for x in v) / (n - 1) if n > 1 else 0.0
    return m, math.sqrt(var / n), n


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    rows, seen = [], set()
    for arg in argv[1:-1]:
        only, path = arg.split(":", 1) if ":" in arg else (None, arg)
        for r in csv.DictReader(open(path)):
            if only is not None and r["group"] != only:
                continue
            key = (r["group"], float(r["U0"]), r["seed"])
            if key in seen:
                raise SystemExit("%s: group %s, U0 = %s, seed %s is in an earlier summary"
                                 % (path, r["group"], r["U0"], r["seed"]))
            seen.add(key)
            if r["status"] == "done" and r["packing"] == "1":
                rows.append(r)
    conditions = sorted({float(r["U0"]) for r in rows})
    qty = ["phi", "Z"] + ["P_Z%d" % k for k in range(7)]
    out = []
    print("%-6s %-6s %-20s %-20s %-9s %-8s %s" % ("U0", "what", "exact", "sleep",
                                                  "diff", "2 se", "verdict"))
    for U0 in conditions:
        for q in qty:
            val = {g: [float(r[q]) for r in rows
                       if r["group"] == g and float(r["U0"]) == U0]
                   for g in ("exact", "sleep")}
            if not val["exact"] or not val["sleep"]:
                continue
            (me, se, ne), (ms, ss, ns) = mean_se(val["exact"]), mean_se(val["sleep"])
            diff, two_se = ms - me, 2 * math.sqrt(se * se + ss * ss)
            within = abs(diff) <= two_se
            tol = TOL.get(q)
            verdict = "within 2 se" if within else "OUTSIDE 2 se"
            if tol is not None:
                verdict += ", within %g" % tol if abs(diff) <= tol else ", OUTSIDE %g" % tol
            print("%-6g %-6s %.4f +- %.4f (%d)  %.4f +- %.4f (%d)  %+.4f  %.4f  %s"
                  % (U0, q, me, se, ne, ms, ss, ns, diff, two_se, verdict))
            out.append([U0, q, ne, me, se, ns, ms, ss, diff, two_se, verdict])
    with open(argv[-1], "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["U0", "quantity", "n_exact", "exact_mean", "exact_se", "n_sleep",
                    "sleep_mean", "sleep_se", "difference", "two_combined_se",
                    "verdict"])
        w.writerows(out)


if __name__ == "__main__":
    main(sys.argv)

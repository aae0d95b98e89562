#!/usr/bin/env python3
"""The rebound-rule table of doc chapter 10, as Markdown, from the csv
that bench/rebound_rules.sh writes (one row per run).

    python3 bench/rebound_table.py [bench/results/rebound_rules/rebound_rules.csv]

One row per case and rule, one column group per seed: how the run ended
(at rest, or the time limit, with the simulated time), the spheres that
left and those the bed holds, phi and Z (in parentheses for a run that
stopped at its time limit: no packing), and the commit that ran it.
A seed not run shows as a dash."""
import csv
import sys

CASES = [("w0.1_r1_U0.5", "r_p = 1 µm, w = 0.1 mJ/m², U0 = 0.5 m/s"),
         ("w0.1_r1_U1", "same, U0 = 1 m/s"),
         ("w0.1_r1_U2", "same, U0 = 2 m/s"),
         ("w0.1_r1_U4", "same, U0 = 4 m/s"),
         ("w0.1_r1_U6", "same, U0 = 6 m/s"),
         ("w0.1_r1_U10", "same, U0 = 10 m/s"),
         ("w30_r50_U4", "r_p = 50 µm, w = 30 mJ/m², U0 = 4 m/s"),
         ("w30_r50_U6", "same, U0 = 6 m/s"),
         ("w30_r50_U10", "same, U0 = 10 m/s")]
RULES = ["remove", "lid", "rerelease"]


def cell(row):
    """One run as table text: ended; left / held; phi; Z; commit."""
    if row is None:
        return ["–"] * 5
    t_ms = float(row["time_s"]) * 1e3
    packing = row["packing"] == "true"
    ended = ("at rest, %.2f ms" if packing else "time limit, %.1f ms") % t_ms
    held = "%s / %s" % (row["left"], row["held"])
    if int(row["rereleased"]) > 0:
        held += ", %s re-released" % row["rereleased"]
    phi = "%.3f" % float(row["phi"])
    z = "%.2f" % float(row["Z"])
    if not packing:
        phi, z = "(%s)" % phi, "(%s)" % z
    return [ended, held, phi, z, row["adem_commit"]]


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else \
        "bench/results/rebound_rules/rebound_rules.csv"
    runs = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            runs[(row["case"], row["rule"], row["seed"])] = row
    seeds = sorted({k[2] for k in runs}, key=int)
    head = ["case (Ad)", "rule"]
    for s in seeds:
        head += ["seed %s: ended" % s, "left / held", "φ", "Z", "commit"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for case, label in CASES:
        first = True
        for rule in RULES:
            rows = [runs.get((case, rule, s)) for s in seeds]
            if all(r is None for r in rows):
                continue
            ad = next(r["Ad"] for r in rows if r is not None)
            name = "%s (%.2g)" % (label, float(ad)) if first else ""
            first = False
            cells = [name, rule]
            for r in rows:
                cells += cell(r)
            print("| " + " | ".join(cells) + " |")
    print()
    print("(from %s; command: python3 bench/rebound_table.py %s)" % (path, path))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""plot_profile.py - plot the profile from the edge inward that analysis_node published.

    plot_profile.py LOG [--out PROFILE.png] [--table PROFILE.dat]

LOG holds epi.profile_t messages: a log of scripts/launch (lcm-logger records the PROFILE
channel), or the file of `analysis_node --profile-url 'file://prof.lcmlog?mode=w'`.  The
last profile in the log is used.  --table writes it as a whitespace-separated table for
gnuplot (one line per row; the header line starts with #); --out draws traction, stress and
junctional tension against the row with their standard errors (matplotlib, Debian's
python3-matplotlib).  Without matplotlib --out is refused with the gnuplot command to use.
"""
import argparse
import math
import sys

import epi

COLUMNS = ["row", "n_cells", "traction", "traction_sem", "stress", "stress_sem", "offset",
           "tension", "tension_sem", "n_junctions"]


def last_profile(path):
    last = None
    for m in epi.read_log(path, kinds=("profile",)):
        last = m.msg
    return last


def table(p):
    """The COLUMNS of a PROFILE of any version by name (epi.profile_columns); counts as int."""
    cols = epi.profile_columns(p)
    rows = []
    for r in range(p.nrows):
        row = [r + 1]
        for c in COLUMNS[1:]:
            v = cols[c][r]
            row.append(int(v) if c.startswith("n_") else float(v))
        rows.append(row)
    return rows


def write_table(p, f):
    f.write("# profile of run %s: %d states to cycle %d\n" % (p.run_id, p.states, p.cycle))
    f.write("# " + " ".join(COLUMNS) + "\n")
    for row in table(p):
        f.write(" ".join("%d" % v if isinstance(v, int) else ("nan" if math.isnan(v) else "%.12g" % v)
                         for v in row) + "\n")


def plot(p, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = table(p)
    r = [x[0] for x in t]
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    ax[0].errorbar(r, [x[2] for x in t], yerr=[x[3] for x in t], marker="o", label="traction")
    ax[0].errorbar(r, [x[4] for x in t], yerr=[x[5] for x in t], marker="s", label="stress")
    ax[0].set_xlabel("row from the edge")
    ax[0].legend()
    ax[1].errorbar(r, [x[7] for x in t], yerr=[x[8] for x in t], marker="o", color="C3")
    ax[1].set_xlabel("row from the edge")
    ax[1].set_ylabel("junctional tension")
    fig.suptitle("run %s: %d states to cycle %d" % (p.run_id, p.states, p.cycle))
    fig.tight_layout()
    fig.savefig(out, dpi=100)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("log")
    ap.add_argument("--out", help="PNG to draw (matplotlib)")
    ap.add_argument("--table", help="gnuplot-ready table to write ('-' for stdout)")
    a = ap.parse_args(argv)
    try:
        p = last_profile(a.log)
    except (OSError, epi.LogError, epi.DecodeError) as e:
        sys.exit("plot_profile: %s" % e)
    if p is None:
        sys.exit("plot_profile: %s: no epi.profile_t message (run analysis_node with "
                 "--profile-url 'file://prof.lcmlog?mode=w', or use a launch log)" % a.log)
    if a.table:
        if a.table == "-":
            write_table(p, sys.stdout)
        else:
            with open(a.table, "w") as f:
                write_table(p, f)
    if a.out:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            sys.exit("plot_profile: matplotlib is not installed (apt-get install "
                     "python3-matplotlib); with --table T: gnuplot -e \"set term png; set "
                     "output '%s'; plot 'T' using 1:3:4 with yerrorlines\"" % a.out)
        plot(p, a.out)
    if not a.table and not a.out:
        write_table(p, sys.stdout)


if __name__ == "__main__":
    main(sys.argv[1:])

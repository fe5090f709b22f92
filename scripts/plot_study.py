#!/usr/bin/python3
"""Plot the outputs of a `vbi ensemble` study folder.

Usage
-----
    /usr/bin/python3 plot_study.py FOLDER [--indicators NAME,NAME,...] [--fmax HZ]

FOLDER must contain the files written by `vbi ensemble`:
summary.json, power.csv, samples.csv, samples.units.json and spectra.csv.
Every figure is written into FOLDER twice, as PNG (dpi 150) and as PDF:

auc_vs_change.{png,pdf}
    One panel per group. x = condition level (the numeric `change` when the
    study has one, else the level labels in plan order), y = two-sided AUC
    for ONE crossing with its interval (power.csv, n = 1), one line per
    indicator.
    Dashed lines at the target AUC and at 0.5 (no information).
auc_vs_crossings.{png,pdf}
    Grid rows = indicators, columns = groups. x = number of crossings
    averaged (log), y = two-sided AUC of the mean over n crossings with its
    interval, one line per non-reference level (viridis: levels are
    ordered); the curves stop at the largest n the replicates support.
    Rows: --indicators, or by default every indicator whose best AUC at the
    largest n exceeds 0.6 (at most 6, best first).
indicator_distributions.{png,pdf}
    Grid rows = up to 4 indicators (same selection), columns = groups: box
    plots of the per-crossing indicator per level (samples with status ok).
spectra_<signal>.{png,pdf}
    One panel per group: median PSD (p50) per level, p05-p95 band for the
    reference and for the level most different from it, the group's
    reference f1 (dashed) and the indicator band band_hz (shaded).

A Markdown table (group x indicator x non-reference level: the rank AUC of
one crossing with DeLong's interval, and the study's answer: the crossings
needed, or why no number is stated) is printed to stdout;
the list of files written goes to stderr so stdout stays pure Markdown.

Only the Debian python3 with matplotlib and numpy is needed.
"""

import argparse
import csv
import json
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import NullFormatter, ScalarFormatter  # noqa: E402

PANEL_IN = 4.0          # ~4 inches per panel, as asked
MAX_COLS = 4            # single-row figures wrap after this many groups
REFERENCE_COLOUR = "black"
AUC_YLIM = (0.4, 1.0)


# --------------------------------------------------------------------------
# small helpers
# --------------------------------------------------------------------------
def fnum(text):
    """CSV field -> float; empty or unparsable fields become NaN."""
    if text is None:
        return math.nan
    text = str(text).strip()
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def tex_safe(text):
    """Matplotlib treats paired '$' as mathtext; labels are plain text."""
    return str(text).replace("$", r"\$")


def md_safe(text):
    """'|' would split a Markdown table cell."""
    return str(text).replace("|", r"\|")


def wrap(text, width=38):
    """Wrap long titles; explicit newlines are kept."""
    parts = str(text).split("\n")
    return "\n".join("\n".join(textwrap.wrap(tex_safe(p), width)) or
                     tex_safe(p) for p in parts)


def panel_grid(n):
    """(rows, cols) for n panels laid out in at most MAX_COLS columns."""
    cols = min(max(n, 1), MAX_COLS)
    return int(math.ceil(n / cols)), cols


def finish_layout(fig):
    """tight_layout, then make sure the suptitle does not sit on the top
    row's titles (tight_layout does not always leave room for it)."""
    fig.tight_layout()
    sup = fig._suptitle  # the Text made by fig.suptitle (or None)
    if sup is None:
        return
    r = fig.canvas.get_renderer()
    h = fig.bbox.height
    sup_bottom = sup.get_window_extent(r).y0 / h
    axes_top = max(ax.get_tightbbox(r).y1 for ax in fig.axes
                   if ax.get_visible()) / h
    overlap = axes_top - sup_bottom + 0.1 / fig.get_figheight()
    if overlap > 0:
        fig.subplots_adjust(top=fig.subplotpars.top - overlap)


def label_panels(fig):
    """Panel labels (a), (b), ... in reading order, so that a caption can refer to each panel."""
    visible = [ax for ax in fig.axes if ax.get_visible() and ax.has_data()]
    for i, ax in enumerate(visible):
        label = "(%s)" % (chr(ord("a") + i) if i < 26 else str(i + 1))
        ax.text(0.015, 0.985, label, transform=ax.transAxes, ha="left", va="top",
                fontsize=9, fontweight="bold")


def save(fig, folder, stem, written):
    label_panels(fig)
    for ext in ("png", "pdf"):
        path = os.path.join(folder, "%s.%s" % (stem, ext))
        # bbox_inches='tight' keeps the legends placed outside the axes
        fig.savefig(path, dpi=150, bbox_inches="tight")
        written.append(path)
    plt.close(fig)


def mark_missing(ax, text="not recorded for this group"):
    """Signals that do not apply to a group (e.g. axle_difference on a
    quarter car) simply have no rows; say so instead of a blank panel."""
    ax.text(0.5, 0.5, tex_safe(text), transform=ax.transAxes,
            ha="center", va="center", color="0.35", fontsize=9, zorder=5,
            bbox=dict(facecolor="white", edgecolor="none", alpha=0.9))


# --------------------------------------------------------------------------
# the study: everything the figures need, read once
# --------------------------------------------------------------------------
class Study:
    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "summary.json")) as fh:
            self.summary = json.load(fh)
        with open(os.path.join(folder, "samples.units.json")) as fh:
            self.units = json.load(fh)
        self.power_rows = read_csv(os.path.join(folder, "power.csv"))
        self.sample_rows = read_csv(os.path.join(folder, "samples.csv"))
        self.spectra_rows = read_csv(os.path.join(folder, "spectra.csv"))

        s = self.summary
        self.target_auc = float(s.get("target_auc", 0.9))
        self.false_alarm_rate = s.get("false_alarm_rate")
        self.condition_key = s.get("condition", {}).get("key", "condition")
        self.groups = sorted(s["groups"], key=lambda g: g["group"])
        self.group_ids = [g["group"] for g in self.groups]

        self._levels()
        self._indicators()
        self._power()
        self._short_labels()

    # -- condition levels in plan order, the reference, numeric changes ---
    def _levels(self):
        labels = list(self.summary.get("condition", {}).get("labels") or [])
        # levels of the first indicator also carry 'change' and tell which
        # level is the reference (it has no AUC of its own)
        first = None
        for g in self.groups:
            for ind in g["indicators"].values():
                first = ind["levels"]
                break
            if first:
                break
        first = first or []
        if not labels:
            labels = [lv["condition"] for lv in first]
        self.levels = labels
        ref = [lv["condition"] for lv in first if lv.get("auc") is None]
        self.reference = ref[0] if ref else labels[0]
        self.others = [lv for lv in labels if lv != self.reference]

        change = {}
        for lv in first:
            c = lv.get("change")
            change[lv["condition"]] = math.nan if c is None else float(c)
        for r in self.power_rows:  # power.csv is the documented source
            c = fnum(r["change"])
            if not math.isnan(c):
                change[r["condition"]] = c
        self.change = change
        # numeric x only when every level has a value; else categorical
        self.numeric = all(not math.isnan(change.get(lv, math.nan))
                           for lv in self.levels)

        # one colour per level: reference black, the others sequential
        cmap = plt.get_cmap("viridis")
        n = len(self.others)
        self.level_colour = {self.reference: REFERENCE_COLOUR}
        for i, lv in enumerate(self.others):
            # stop at 0.85: viridis' last yellow is unreadable on white
            self.level_colour[lv] = cmap(0.85 * i / max(n - 1, 1))

    def level_x(self, level):
        if self.numeric:
            return self.change[level]
        return float(self.levels.index(level))

    # -- indicators: name -> (signal, indicator), plan order, units --------
    def _indicators(self):
        self.split = {}
        for r in self.power_rows:
            self.split[r["signal"] + "_" + r["indicator"]] = (
                r["signal"], r["indicator"])
        self.indicators = []   # plan order: first appearance over groups
        self.present = {}      # group id -> set of indicator names
        for g in self.groups:
            names = set()
            for name in g["indicators"]:
                names.add(name)
                if name not in self.indicators:
                    self.indicators.append(name)
                if name not in self.split:  # no power rows: guess split
                    sig, _, ind = name.rpartition("_")
                    for known in ("band_power", "peak_frequency"):
                        if name.endswith("_" + known):
                            sig, ind = name[:-len(known) - 1], known
                    self.split[name] = (sig, ind)
            self.present[g["group"]] = names
        self.signals = []
        for name in self.indicators:
            if self.split[name][0] not in self.signals:
                self.signals.append(self.split[name][0])

    def unit(self, name):
        u = self.units.get(name, {}).get("unit", "")
        if not u:
            for g in self.groups:
                u = g["indicators"].get(name, {}).get("unit", "") or u
        return u

    def pretty(self, name):
        sig, ind = self.split[name]
        return "%s %s" % (sig, ind)

    def axis_label(self, name):
        u = self.unit(name)
        return "%s [%s]" % (self.pretty(name), u) if u else self.pretty(name)

    # -- power curves: (group, name, level) -> arrays over n --------------
    def _power(self):
        tmp = {}
        for r in self.power_rows:
            key = (int(r["group"]), r["signal"] + "_" + r["indicator"],
                   r["condition"])
            tmp.setdefault(key, []).append(
                (fnum(r["n_crossings"]), fnum(r["auc"]), fnum(r["auc_low"]),
                 fnum(r["auc_high"])))
        self.power = {}
        for key, rows in tmp.items():
            rows.sort()
            a = np.array(rows, dtype=float)
            self.power[key] = {"n": a[:, 0], "auc": a[:, 1],
                               "low": a[:, 2], "high": a[:, 3]}

    def auc_at(self, gid, name, level, n=1):
        """(auc, low, high) of the mean over n crossings, NaNs if absent."""
        p = self.power.get((gid, name, level))
        if p is not None:
            hit = np.nonzero(p["n"] == n)[0]
            if hit.size and not math.isnan(p["auc"][hit[0]]):
                i = hit[0]
                return p["auc"][i], p["low"][i], p["high"][i]
        return math.nan, math.nan, math.nan

    def rank_auc(self, gid, name, level):
        """(auc, low, high): summary.json's one-crossing rank AUC."""
        for lv in self._summary_levels(gid, name):
            if lv["condition"] == level and lv.get("auc") is not None:
                ci = lv.get("auc_ci") or [None, None]
                return float(lv["auc"]), fnum(ci[0]), fnum(ci[1])
        return math.nan, math.nan, math.nan

    def answer(self, gid, name, level):
        """The study's answer for a cell: a number, or why none."""
        for lv in self._summary_levels(gid, name):
            if lv["condition"] == level:
                return lv.get("answer")
        return None

    def _summary_levels(self, gid, name):
        for g in self.groups:
            if g["group"] == gid:
                return g["indicators"].get(name, {}).get("levels", [])
        return []

    def crossings_needed(self, gid, name, level):
        for lv in self._summary_levels(gid, name):
            if lv["condition"] == level:
                return lv.get("crossings_needed")
        return None

    def best_auc_at_largest_n(self, name):
        best = -math.inf
        for (gid, nm, lv), p in self.power.items():
            # the largest n the replicates support (beyond, power.csv
            # leaves the AUC empty)
            if nm == name and np.any(~np.isnan(p["auc"])):
                best = max(best, float(np.nanmax(p["auc"])))
        return best

    # -- group labels: drop key=value pairs that every group shares -------
    def _short_labels(self):
        tokens = [g.get("label", "group %d" % g["group"]).split()
                  for g in self.groups]
        parsable = all(t and all("=" in x for x in t) for t in tokens)
        common = set(tokens[0]) if tokens else set()
        for t in tokens[1:]:
            common &= set(t)
        self.common = [x for x in (tokens[0] if tokens else [])
                       if x in common] if parsable else []
        self.short = {}
        for g, t in zip(self.groups, tokens):
            keep = [x for x in t if x not in common] if parsable else t
            # a single group shares everything with itself: keep it whole
            self.short[g["group"]] = " ".join(keep or t) or g.get("label", "")

    def suptitle(self, what):
        bits = [what, "condition: %s" % self.condition_key]
        if self.common:
            bits.append("fixed: " + " ".join(self.common))
        return tex_safe(" | ".join(bits))

    # -- samples: finite, ok values of one column per level ---------------
    def sample_values(self, gid, name, level):
        out = []
        for r in self.sample_rows:
            if r.get("status", "ok") != "ok":
                continue
            if fnum(r["group"]) != gid or r["condition"] != level:
                continue
            v = fnum(r.get(name))
            if not math.isnan(v):
                out.append(v)
        return np.array(out, dtype=float)

    # -- spectra: (group, signal, level) -> dict of arrays -----------------
    def spectra(self):
        tmp = {}
        for r in self.spectra_rows:
            key = (int(r["group"]), r["signal"], r["condition"])
            tmp.setdefault(key, []).append(
                (fnum(r["frequency_hz"]), fnum(r["p05"]), fnum(r["p50"]),
                 fnum(r["p95"])))
        out = {}
        for key, rows in tmp.items():
            rows.sort()
            a = np.array(rows, dtype=float)
            out[key] = {"f": a[:, 0], "p05": a[:, 1], "p50": a[:, 2],
                        "p95": a[:, 3]}
        return out


# --------------------------------------------------------------------------
# indicator selection
# --------------------------------------------------------------------------
def select_indicators(study, requested, limit):
    """--indicators when given, else best-AUC-at-largest-n > 0.6."""
    if requested:
        unknown = [n for n in requested if n not in study.indicators]
        if unknown:
            sys.exit("unknown indicator(s) %s; available: %s"
                     % (", ".join(unknown), ", ".join(study.indicators)))
        return requested[:limit]
    ranked = sorted(study.indicators, key=study.best_auc_at_largest_n,
                    reverse=True)
    chosen = [n for n in ranked if study.best_auc_at_largest_n(n) > 0.6]
    if not chosen:
        # nothing separates: still show the least hopeless ones
        print("note: no indicator reaches AUC > 0.6 at the largest n; "
              "showing the best ones", file=sys.stderr)
        chosen = ranked[:3]
    return chosen[:limit]


# --------------------------------------------------------------------------
# figure 1: AUC for one crossing vs condition level
# --------------------------------------------------------------------------
def indicator_styles(study):
    """Colour = signal, marker + line style = indicator: with 4 signals x
    3 indicators a single colour per line would be unreadable."""
    sig_col = {s: plt.get_cmap("tab10")(i % 10)
               for i, s in enumerate(study.signals)}
    kinds = []
    for name in study.indicators:
        if study.split[name][1] not in kinds:
            kinds.append(study.split[name][1])
    markers = ["o", "s", "^", "D", "v", "P"]
    dashes = ["-", "--", ":", "-."]
    kind_style = {k: (markers[i % len(markers)], dashes[i % len(dashes)])
                  for i, k in enumerate(kinds)}
    out = {}
    for name in study.indicators:
        sig, kind = study.split[name]
        m, ls = kind_style[kind]
        out[name] = dict(color=sig_col[sig], marker=m, linestyle=ls)
    return out


def setup_level_axis(ax, study, label_ticks=True):
    xs = [study.level_x(lv) for lv in study.levels]
    ax.set_xticks(xs)
    if study.numeric:
        ticks = ["%g" % study.change[lv] for lv in study.levels]
        ax.set_xlabel(tex_safe("%s (change)" % study.condition_key))
    else:
        ticks = list(study.levels)
        ax.set_xlabel(tex_safe("%s level" % study.condition_key))
    # the reference is on the axis for orientation; its AUC is 0.5 by
    # definition and is not plotted
    ticks = [tex_safe(t) + ("\n(ref)" if lv == study.reference else "")
             for t, lv in zip(ticks, study.levels)]
    ax.set_xticklabels(ticks if label_ticks else [], fontsize=8)
    span = (max(xs) - min(xs)) or 1.0
    ax.set_xlim(min(xs) - 0.08 * span, max(xs) + 0.08 * span)


def fig_auc_vs_change(study, folder, written):
    rows, cols = panel_grid(len(study.groups))
    fig, axes = plt.subplots(rows, cols, sharey=True, squeeze=False,
                             figsize=(PANEL_IN * cols, 3.4 * rows))
    styles = indicator_styles(study)
    names = study.indicators
    # dodge the indicators sideways a little so their error bars do not
    # sit exactly on top of each other
    xs_all = [study.level_x(lv) for lv in study.levels]
    step = (np.min(np.diff(sorted(xs_all))) if len(xs_all) > 1 else 1.0)
    dodge = 0.35 * step / max(len(names), 1)

    for k, g in enumerate(study.groups):
        ax = axes.flat[k]
        gid = g["group"]
        drawn = 0
        for j, name in enumerate(names):
            if name not in study.present[gid]:
                continue
            x, y, lo, hi = [], [], [], []
            for lv in study.others:
                a, l, h = study.auc_at(gid, name, lv, 1)
                x.append(study.level_x(lv) + (j - (len(names) - 1) / 2)
                         * dodge)
                y.append(a)
                lo.append(a - l)
                hi.append(h - a)
            y = np.array(y)
            # NaN CIs (missing fields) -> no bar instead of a crash
            yerr = np.nan_to_num(np.clip(np.array([lo, hi]), 0, None))
            ax.errorbar(x, y, yerr=yerr, capsize=2, markersize=4,
                        linewidth=1.1, elinewidth=0.8, **styles[name])
            drawn += 1
        ax.axhline(study.target_auc, color="tab:red", linestyle="--",
                   linewidth=1)
        ax.axhline(0.5, color="0.5", linestyle="--", linewidth=1)
        ax.set_ylim(*AUC_YLIM)
        setup_level_axis(ax, study)
        ax.set_title(wrap(study.short[gid]), fontsize=10)
        ax.grid(alpha=0.3)
        if k % cols == 0:
            ax.set_ylabel("two-sided AUC, 1 crossing [-]")
        if not drawn:
            mark_missing(ax, "no indicators")
    for ax in axes.flat[len(study.groups):]:
        ax.set_visible(False)

    handles = [Line2D([], [], label=tex_safe(study.pretty(n)), **styles[n])
               for n in names]
    handles += [Line2D([], [], color="tab:red", linestyle="--",
                       label="target AUC = %g" % study.target_auc),
                Line2D([], [], color="0.5", linestyle="--",
                       label="0.5 (no information)")]
    fig.suptitle(study.suptitle("AUC for one crossing (error bars: CI)"),
                 fontsize=10)
    finish_layout(fig)
    fig.legend(handles=handles, loc="center left", bbox_to_anchor=(1.0, 0.5),
               fontsize=8, frameon=False)
    save(fig, folder, "auc_vs_change", written)


# --------------------------------------------------------------------------
# figure 2: AUC vs number of crossings
# --------------------------------------------------------------------------
def fig_auc_vs_crossings(study, folder, names, written):
    nr, nc = len(names), len(study.groups)
    fig, axes = plt.subplots(nr, nc, sharex=True, sharey=True, squeeze=False,
                             figsize=(PANEL_IN * nc, 2.8 * nr + 0.6))
    crossings = sorted({float(n) for p in study.power.values()
                        for n in p["n"] if not math.isnan(n)})
    for i, name in enumerate(names):
        for k, g in enumerate(study.groups):
            ax = axes[i, k]
            gid = g["group"]
            if name not in study.present[gid]:
                mark_missing(ax)
            for lv in study.others:
                p = study.power.get((gid, name, lv))
                if p is None:
                    continue
                c = study.level_colour[lv]
                ax.plot(p["n"], p["auc"], marker="o", markersize=3,
                        color=c, linewidth=1.2)
                ax.fill_between(p["n"], p["low"], p["high"], color=c,
                                alpha=0.2, linewidth=0)
            ax.axhline(study.target_auc, color="tab:red", linestyle="--",
                       linewidth=1)
            ax.axhline(0.5, color="0.5", linestyle=":", linewidth=1)
            ax.set_xscale("log")
            ax.grid(alpha=0.3, which="major")
            if i == 0:
                ax.set_title(wrap(study.short[gid]), fontsize=10)
            if k == 0:
                ax.set_ylabel(wrap("AUC, " + study.pretty(name), 26),
                              fontsize=9)
            if i == nr - 1:
                ax.set_xlabel("crossings averaged, n")
    # A two-sided AUC should never be below 0.5, but vbi's power[n] keeps
    # the direction found for one crossing: when the mean over n crossings
    # moves the other way (skewed/bimodal indicators) the curve drops below
    # 0.5. Show those points instead of clipping them, and shade the region.
    # The CI bands may still leave the plot: at large n they are very wide.
    low = min([0.4] + [float(np.nanmin(study.power[(g["group"], n, lv)]
                                       ["auc"]))
                       for n in names for g in study.groups
                       for lv in study.others
                       if (g["group"], n, lv) in study.power])
    ylo = min(0.4, math.floor((low - 0.02) * 10) / 10)
    axes[0, 0].set_ylim(max(ylo, 0.0), 1.0)
    if ylo < 0.4:
        for ax in axes.flat:
            ax.axhspan(0.0, 0.5, color="0.5", alpha=0.08, linewidth=0)
    if crossings:
        axes[0, 0].set_xticks(crossings)
        axes[0, 0].xaxis.set_major_formatter(ScalarFormatter())
        axes[0, 0].xaxis.set_minor_formatter(NullFormatter())
        axes[0, 0].set_xlim(crossings[0] * 0.8, crossings[-1] * 1.25)

    handles = [Line2D([], [], color=study.level_colour[lv], marker="o",
                      markersize=3, label=tex_safe(lv))
               for lv in study.others]
    handles += [Patch(color="0.6", alpha=0.4, label="CI"),
                Line2D([], [], color="tab:red", linestyle="--",
                       label="target AUC = %g" % study.target_auc)]
    if ylo < 0.4:
        handles.append(Patch(color="0.5", alpha=0.15,
                             label="AUC < 0.5: direction\nreversed vs. "
                                   "1 crossing"))
    fig.suptitle(study.suptitle("two-sided AUC of the mean over n crossings"
                                " (reference: %s)" % study.reference),
                 fontsize=10)
    finish_layout(fig)
    fig.legend(handles=handles, loc="center left", bbox_to_anchor=(1.0, 0.5),
               fontsize=8, frameon=False,
               title=tex_safe(study.condition_key), title_fontsize=8)
    save(fig, folder, "auc_vs_crossings", written)


# --------------------------------------------------------------------------
# figure 3: indicator distributions per level
# --------------------------------------------------------------------------
def fig_distributions(study, folder, names, written):
    nr, nc = len(names), len(study.groups)
    fig, axes = plt.subplots(nr, nc, sharey="row", squeeze=False,
                             figsize=(PANEL_IN * nc, 2.8 * nr + 0.6))
    for i, name in enumerate(names):
        logy = study.split[name][1] == "band_power"
        for k, g in enumerate(study.groups):
            ax = axes[i, k]
            gid = g["group"]
            data, pos, cols = [], [], []
            for j, lv in enumerate(study.levels):
                v = study.sample_values(gid, name, lv)
                if logy:
                    v = v[v > 0]  # log axis: non-positive values cannot show
                if v.size:
                    data.append(v)
                    pos.append(j)
                    cols.append(study.level_colour[lv])
            if data:
                bp = ax.boxplot(data, positions=pos, widths=0.6,
                                patch_artist=True,
                                medianprops=dict(color="tab:orange"),
                                flierprops=dict(marker=".", markersize=2,
                                                markeredgecolor="0.4"))
                for patch, c in zip(bp["boxes"], cols):
                    patch.set_facecolor(c)
                    patch.set_alpha(0.55)
            else:
                mark_missing(ax)
            if logy:
                ax.set_yscale("log")
            ax.set_xticks(range(len(study.levels)))
            ax.set_xlim(-0.6, len(study.levels) - 0.4)
            ax.set_xticklabels([tex_safe(lv) for lv in study.levels],
                               fontsize=8,
                               rotation=30 if max(map(len, study.levels))
                               > 6 else 0)
            ax.grid(alpha=0.3, axis="y")
            if i == 0:
                ax.set_title(wrap(study.short[gid]), fontsize=10)
            if k == 0:
                ax.set_ylabel(wrap(study.axis_label(name), 28), fontsize=9)
            if i == nr - 1:
                ax.set_xlabel(tex_safe("%s level" % study.condition_key))
    fig.suptitle(study.suptitle("indicator per crossing (status ok); box: "
                                "quartiles, whiskers 1.5 IQR"), fontsize=10)
    finish_layout(fig)
    save(fig, folder, "indicator_distributions", written)


# --------------------------------------------------------------------------
# figure 4: spectra per signal
# --------------------------------------------------------------------------
def most_different(spec, gid, signal, study, fmax):
    """The level whose median PSD is furthest from the reference's:
    sum |p50 - p50_ref| / sum p50_ref over (0, fmax]. Weighting by power
    (rather than a mean log ratio) keeps low-energy noise at high
    frequencies from deciding which level is 'most different'."""
    ref = spec.get((gid, signal, study.reference))
    best, score = None, -1.0
    if ref is None:
        return None
    for lv in study.others:
        s = spec.get((gid, signal, lv))
        if s is None or s["f"].shape != ref["f"].shape:
            continue
        m = (s["f"] > 0) & (s["f"] <= fmax) & np.isfinite(s["p50"]) & \
            np.isfinite(ref["p50"])
        if not m.any() or ref["p50"][m].sum() <= 0:
            continue
        d = float(np.abs(s["p50"][m] - ref["p50"][m]).sum()
                  / ref["p50"][m].sum())
        if d > score:
            best, score = lv, d
    return best


def psd_unit(study, signal):
    u = study.unit(signal + "_rms")
    if u:
        return "(%s)^2/Hz" % u
    u = study.unit(signal + "_band_power")
    return "%s/Hz" % u if u else ""


def fig_spectra(study, folder, fmax, written):
    spec = study.spectra()
    signals = [s for s in study.signals
               if any(k[1] == s for k in spec)]
    for signal in signals:
        rows, cols = panel_grid(len(study.groups))
        fig, axes = plt.subplots(rows, cols, sharey=True, squeeze=False,
                                 figsize=(PANEL_IN * cols, 3.2 * rows))
        for k, g in enumerate(study.groups):
            ax = axes.flat[k]
            gid = g["group"]
            far = most_different(spec, gid, signal, study, fmax)
            any_line = False
            # reference last so the black line stays on top
            for lv in study.others + [study.reference]:
                s = spec.get((gid, signal, lv))
                if s is None:
                    continue
                m = s["f"] <= fmax
                c = study.level_colour[lv]
                # log axis: mask non-positive values instead of dropping
                # them silently inside matplotlib
                p50 = np.where(s["p50"][m] > 0, s["p50"][m], np.nan)
                ax.plot(s["f"][m], p50, color=c,
                        linewidth=1.6 if lv == study.reference else 1.1)
                if lv in (study.reference, far):
                    lo = np.where(s["p05"][m] > 0, s["p05"][m], np.nan)
                    hi = np.where(s["p95"][m] > 0, s["p95"][m], np.nan)
                    ax.fill_between(s["f"][m], lo, hi, color=c, alpha=0.2,
                                    linewidth=0)
                    if lv != study.reference:
                        # thin edges: the two bands overlap almost entirely
                        for edge in (lo, hi):
                            ax.plot(s["f"][m], edge, color=c, linewidth=0.6,
                                    linestyle="--")
                any_line = True
            f1 = g.get("reference_f1_hz")
            band = g.get("band_hz") or []
            if len(band) == 2:
                ax.axvspan(band[0], band[1], color="tab:red", alpha=0.08)
            if f1 is not None:
                ax.axvline(f1, color="tab:red", linestyle="--", linewidth=1)
            if not any_line:
                mark_missing(ax, "%s not recorded for this group" % signal)
            ax.set_yscale("log")
            ax.set_xlim(0, fmax)
            ax.grid(alpha=0.3)
            title = study.short[gid]
            if far:
                title += "\np05-p95 bands: %s and %s" % (study.reference, far)
            ax.set_title(wrap(title, 44), fontsize=9)
            ax.set_xlabel("frequency [Hz]")
            if k % cols == 0:
                u = psd_unit(study, signal)
                # two lines: one line is taller than a 3 in panel
                ax.set_ylabel(tex_safe("PSD of %s%s" % (
                    signal, "\n[%s]" % u if u else "")), fontsize=9)
        for ax in axes.flat[len(study.groups):]:
            ax.set_visible(False)
        handles = [Line2D([], [], color=study.level_colour[lv],
                          label=tex_safe(lv) +
                          (" (ref)" if lv == study.reference else ""))
                   for lv in study.levels]
        f1s = sorted({round(g["reference_f1_hz"], 3) for g in study.groups
                      if g.get("reference_f1_hz") is not None})
        handles += [Patch(color="0.6", alpha=0.4, label="p05-p95"),
                    Line2D([], [], color="tab:red", linestyle="--",
                           label="reference f1 = %s Hz"
                           % ", ".join("%g" % f for f in f1s)),
                    Patch(color="tab:red", alpha=0.15, label="band_hz")]
        # The resolution: the zero-padded grid, and what a record can separate (~1/T, T the
        # signal's window: 0.75 s for an axle on the 15 m bridge at 20 m/s resolves ~1.3 Hz).
        freqs = sorted({float(f) for k, rows in spec.items() if k[1] == signal
                        for f in rows["f"]})
        grid = freqs[1] - freqs[0] if len(freqs) > 1 else float("nan")
        fig.suptitle(study.suptitle("median PSD (p50) of %s; grid %.3g Hz, a record of T s "
                                    "resolves ~1/T" % (signal, grid)),
                     fontsize=10)
        finish_layout(fig)
        fig.legend(handles=handles, loc="center left",
                   bbox_to_anchor=(1.0, 0.5), fontsize=8, frameon=False)
        save(fig, folder, "spectra_%s" % signal, written)


# --------------------------------------------------------------------------
# the Markdown table
# --------------------------------------------------------------------------
def fmt(x, digits=3):
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) \
        else "%.*f" % (digits, x)


def markdown_table(study):
    crossings = sorted({int(n) for p in study.power.values()
                        for n in p["n"] if not math.isnan(n)})
    lines = ["| group | indicator | level | rank AUC (1 crossing) [CI] | "
             "crossings needed for AUC >= target |",
             "|---|---|---|---|---|"]
    for g in study.groups:
        gid = g["group"]
        for name in sorted(study.present[gid]):
            for lv in study.others:
                a, lo, hi = study.rank_auc(gid, name, lv)
                need_s = study.answer(gid, name, lv) or "n/a"
                lines.append("| %s | %s | %s | %s [%s, %s] | %s |" % (
                    md_safe(g.get("label", gid)), md_safe(name), md_safe(lv),
                    fmt(a), fmt(lo), fmt(hi), md_safe(need_s)))
    fd = study.summary.get("false_detection")
    caption = ("Target AUC = %g (two-sided, mean over n crossings), stated "
               "from the lower bound of its interval: a stated number is too "
               "small with probability <= %s (docs/theory.md section 9); "
               "reference level: %s; crossings planned: %s." % (
                   study.target_auc, "n/a" if fd is None else "%g" % fd,
                   study.reference, ", ".join(map(str, crossings))))
    return "\n".join(lines) + "\n\n" + caption


# --------------------------------------------------------------------------
# plausibility notes (stderr): things in the data a reader should know
# --------------------------------------------------------------------------
def data_notes(study):
    notes = []
    unsupported = sum(int(np.sum(np.isnan(p["auc"])))
                      for p in study.power.values())
    if unsupported:
        notes.append(
            "%d power.csv rows are beyond the crossings the replicates "
            "support (their AUC is left empty; a statement at n crossings "
            "needs about 2.3 n replicates, docs/theory.md section 9)."
            % unsupported)
    # peak frequencies stuck at the search band edges are a windowing
    # artefact, not a resonance
    spec_f = sorted({fnum(r["frequency_hz"]) for r in study.spectra_rows})
    df = spec_f[1] - spec_f[0] if len(spec_f) > 1 else 0.0
    for name in study.indicators:
        if study.split[name][1] != "peak_frequency" or df <= 0:
            continue
        v, hits = 0, 0
        for g in study.groups:
            band = g.get("search_band_hz") or []
            if len(band) != 2 or name not in study.present[g["group"]]:
                continue
            for lv in study.levels:
                x = study.sample_values(g["group"], name, lv)
                v += x.size
                hits += int(np.sum((x < band[0] + df) | (x > band[1] - df)))
        if v and hits / v > 0.2:
            notes.append("%s: %.0f%% of the samples sit within one PSD bin "
                         "of the search band edges." % (name,
                                                         100.0 * hits / v))
    return notes


# --------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(
        description="Plot a `vbi ensemble` output folder (see the module "
                    "docstring).")
    ap.add_argument("folder")
    ap.add_argument("--indicators", default="",
                    help="comma list, e.g. bridge_mid_acc_rms,"
                         "axle_difference_band_power (rows of the crossing "
                         "and distribution figures)")
    ap.add_argument("--fmax", type=float, default=30.0,
                    help="upper frequency of the spectra plots [Hz]")
    args = ap.parse_args(argv)

    study = Study(args.folder)
    requested = [s.strip() for s in args.indicators.split(",") if s.strip()]
    written = []
    fig_auc_vs_change(study, args.folder, written)
    rows = select_indicators(study, requested, 6)
    fig_auc_vs_crossings(study, args.folder, rows, written)
    fig_distributions(study, args.folder, rows[:4], written)
    fig_spectra(study, args.folder, args.fmax, written)

    print(markdown_table(study))
    for note in data_notes(study):
        print("note: " + note, file=sys.stderr)
    print("\nwritten:\n  " + "\n  ".join(written), file=sys.stderr)


if __name__ == "__main__":
    main()

"""vbi from Python: `vbi run`, `vbi modes` and `vbi study` in-process (a study in memory, or into
the folder of `vbi study --out DIR`, resumable: see :func:`study`).

The keys are those of the command line (`vbi --help`), given as a dict ``{"section.key": value}``;
every value is turned into the text the command line would read:

* ``str``: as it is;
* ``bool``: ``true`` / ``false``;
* ``int`` (and numpy integers): ``str(int(v))``;
* ``float`` (and numpy floats): ``repr(float(v))``, the shortest text that reads back as the same
  double (``0.1`` -> ``"0.1"``, ``20.0`` -> ``"20.0"``: an integer key refuses it as the command
  line refuses ``--bridge.elements_per_span 20.0``);
* a list or tuple (or 1-D numpy array): its items converted so and joined by ``,`` -- but by
  `` | `` for the keys whose levels are ``|``-separated (``study.levels`` and ``study.axis.*``,
  whose values may themselves hold commas: ``bridge.damage`` levels);
* ``None``: the empty text (an optional key unset).

Errors are the command line's: bad input raises :class:`InputError` (a ``ValueError``) whose
message is the line ``vbi`` prints after ``vbi: error:`` -- it starts with the key -- and whose
``key`` attribute is the key; a numerical failure raises :class:`NumericalError` (a
``RuntimeError``) with ``step`` and ``time``. The GIL is released while a crossing or a study runs.

Results: numpy arrays in dicts of columns, or pandas DataFrames with ``as_frame=True`` (pandas is
not needed otherwise).
"""
import json as _json
import numbers as _numbers

import numpy as _np

from ._vbi import InputError, NumericalError, __version__  # noqa: F401
from . import _vbi

__all__ = ["run", "modes", "mode_shapes", "study", "read_history", "key_text", "InputError", "NumericalError", "__version__"]

_LEVEL_KEYS = ("study.levels",)
_LEVEL_PREFIXES = ("study.axis.",)


def _scalar_text(key, value):
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, _np.bool_)):
        return "true" if value else "false"
    if isinstance(value, _numbers.Integral):
        return str(int(value))
    if isinstance(value, _numbers.Real):
        return repr(float(value))
    raise TypeError(f"{key}: a value must be a str, bool, int, float or a list of them, "
                    f"not {type(value).__name__}")


def key_text(key, value):
    """The text the command line would read for `key` given `value` (see the module's doc)."""
    if value is None:
        return ""
    if isinstance(value, _np.ndarray):
        value = value.tolist() if value.ndim > 0 else value.item()
    if isinstance(value, (list, tuple)):
        levels = key in _LEVEL_KEYS or key.startswith(_LEVEL_PREFIXES)
        return (" | " if levels else ",").join(_scalar_text(key, v) for v in value)
    return _scalar_text(key, value)


def _keys(keys):
    if keys is None:
        return {}
    if not hasattr(keys, "items"):
        raise TypeError("keys must be a dict of key -> value")
    out = {}
    for k, v in keys.items():
        if not isinstance(k, str):
            raise TypeError(f"a key must be a str (section.key), not {type(k).__name__}")
        out[k] = key_text(k, v)
    return out


def _frame(columns, as_frame):
    if not as_frame:
        return columns
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the installation
        raise ImportError("as_frame=True needs pandas (apt-get install python3-pandas)") from e
    return pandas.DataFrame(columns)


def run(keys=None, *, config=None, as_frame=False, max_memory=8.0, max_time=86400.0):
    """One crossing, as ``vbi run [--config CONFIG] --KEY VALUE ...``.

    Returns a dict:

    * ``history``: column -> numpy array, the columns of history.csv in its order (a DataFrame
      with ``as_frame=True``);
    * ``units``: column -> unit (``m/s^2``, ``m``, ``N``, ...);
    * ``psd``: with ``output.psd``, psd.csv's columns (``frequency_hz`` and one per signal;
      a DataFrame with ``as_frame``), else None;
    * ``metadata``: run.json as a dict (the resolved keys, bridge frequencies, counters, band
      powers, wall time).

    ``max_memory`` [GiB] and ``max_time`` [s] are the command line's ``--max-memory`` and
    ``--max-time``: a crossing estimated above either is refused before it is built.
    """
    raw = _vbi.run(_keys(keys), config, max_memory, max_time)
    psd = raw["psd"]
    return {
        "history": _frame(raw["history"], as_frame),
        "units": raw["units"],
        "psd": None if psd is None else _frame(psd, as_frame),
        "metadata": _json.loads(raw["manifest"]),
    }


def modes(keys=None, count=6, *, config=None, max_memory=8.0, max_time=86400.0):
    """The bridge's lowest `count` natural frequencies [Hz] (numpy array), as ``vbi modes``."""
    if isinstance(count, bool) or not isinstance(count, _numbers.Integral):
        raise TypeError("count must be an integer")
    return _vbi.modes(_keys(keys), int(count), config, max_memory, max_time)


def mode_shapes(keys=None, count=6, *, config=None, max_memory=8.0, max_time=86400.0):
    """Frequencies, modal masses and mode shapes, as ``vbi modes --shapes FILE``.

    Returns ``{"frequencies_hz": array, "modal_mass_kg": array, "shapes": {column: array}}``;
    the columns are ``x_m`` (every node) and ``mode<i>_disp`` [-], ``mode<i>_rot`` [1/m], each
    mode scaled to a largest deflection of +1 (its modal mass is that of this scaling).
    """
    if isinstance(count, bool) or not isinstance(count, _numbers.Integral):
        raise TypeError("count must be an integer")
    return _vbi.mode_shapes(_keys(keys), int(count), config, max_memory, max_time)


def _sample_column(unit_type, storage, values):
    if storage == "integer":
        a = _np.asarray(values)
        return a.astype(_np.int64) if a.size == 0 or a.max() < 2**63 else a
    if storage == "number":
        return _np.asarray(values)
    if unit_type == "number":  # a key's value as written: parsed as the CSV reader would
        return _np.array([float(v) if v != "" else _np.nan for v in values], dtype=float)
    return _np.array(values, dtype=object)


def _number(x):
    return _np.nan if x is None else float(x)


def _axis_values(summary, units, group):
    """{axis key: its value in `group`} (the index layout's mixed radix, axis 0 most significant),
    typed as samples.csv types the axis column."""
    axes = summary["axes"]
    levels = []
    for a in reversed(axes):
        levels.append(group % len(a["values"]))
        group //= len(a["values"])
    levels.reverse()
    out = {}
    for a, k in zip(axes, levels):
        v = a["values"][k]
        out[a["key"]] = float(v) if units.get(a["key"], {}).get("type") == "number" else v
    return out


def _nullable_integers(values, as_frame):
    if as_frame:
        import pandas
        return pandas.array(values, dtype="Int64")
    return _np.array(values, dtype=object)


def _tables(summary, units, indicators, as_frame):
    """The power table (power.csv's rows, with the group's label and axis values) and the
    crossings-needed table (one row a group x indicator x changed level: summary.json's
    statement), both from summary.json."""
    names = {name: (signal, indicator) for name, signal, indicator in indicators}
    axis_keys = [a["key"] for a in summary["axes"]]
    power = {k: [] for k in ["group", "label", *axis_keys, "signal", "indicator", "condition",
                             "change", "n_crossings", "auc", "auc_low", "auc_high",
                             "detection_rate", "detection_low", "detection_high", "supported"]}
    crossings = {k: [] for k in ["group", "label", *axis_keys, "signal", "indicator", "condition",
                                 "change", "n_pairs", "crossings_needed", "verdict", "answer",
                                 "crossings_estimate", "effect_size", "effect_size_low",
                                 "effect_size_high", "auc", "auc_low", "auc_high", "mean_change", "mean_change_low",
                                 "mean_change_high", "direction", "supported_crossings",
                                 "replicates_needed"]}
    for g in summary["groups"]:
        where = {"group": g["group"], "label": g["label"],
                 **_axis_values(summary, units, g["group"])}
        for name, ind in g["indicators"].items():
            signal, indicator = names[name]
            for lv in ind["levels"]:
                if "power" not in lv:  # the reference level
                    continue
                row = {**where, "signal": signal, "indicator": indicator,
                       "condition": lv["condition"], "change": _number(lv["change"])}
                for pt in lv["power"]:
                    for k, v in row.items():
                        power[k].append(v)
                    power["n_crossings"].append(pt["n_crossings"])
                    power["auc"].append(_number(pt["auc"]))
                    power["auc_low"].append(_number(pt["auc_ci"][0]))
                    power["auc_high"].append(_number(pt["auc_ci"][1]))
                    power["detection_rate"].append(_number(pt["detection_rate"]))
                    power["detection_low"].append(_number(pt["detection_ci"][0]))
                    power["detection_high"].append(_number(pt["detection_ci"][1]))
                    power["supported"].append(bool(pt["supported"]))
                for k, v in row.items():
                    crossings[k].append(v)
                crossings["n_pairs"].append(lv["n_pairs"])
                crossings["crossings_needed"].append(lv["crossings_needed"])
                crossings["verdict"].append(lv["verdict"])
                crossings["answer"].append(lv["answer"])
                est = lv.get("crossings_estimate")  # summary.json since 83833e1
                crossings["crossings_estimate"].append(_np.inf if est == "inf" else _number(est))
                for k in ("effect_size", "auc", "mean_change"):
                    crossings[k].append(_number(lv[k]))
                    crossings[k + "_low"].append(_number(lv[k + "_ci"][0]))
                    crossings[k + "_high"].append(_number(lv[k + "_ci"][1]))
                crossings["direction"].append(lv["direction"])
                sup = lv["supported_crossings"]
                crossings["supported_crossings"].append(_np.inf if sup == "any" else _number(sup))
                crossings["replicates_needed"].append(lv["replicates_needed"])

    def columns(table, integers, nullable, texts, flags):
        out = {}
        for k, v in table.items():
            if k in nullable:
                out[k] = _nullable_integers(v, as_frame)
            elif k in integers:
                out[k] = _np.array(v, dtype=_np.int64)
            elif k in flags:
                out[k] = _np.array(v, dtype=bool)
            elif k in texts or (k in axis_keys and units.get(k, {}).get("type") != "number"):
                out[k] = _np.array(v, dtype=object)
            else:
                out[k] = _np.array(v, dtype=float)
        return _frame(out, as_frame)

    texts = {"label", "signal", "indicator", "condition", "verdict", "answer"}
    return (columns(power, {"group", "n_crossings"}, set(), texts, {"supported"}),
            columns(crossings, {"group", "n_pairs", "direction"},
                    {"crossings_needed", "replicates_needed"}, texts, set()))


def _read_csv_columns(path):
    import csv
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    return header, {name: [row[j] for row in rows[1:]] for j, name in enumerate(header)}


def _read_folder(folder):
    """samples, units, spectra, summary, answer of a `vbi study` folder, typed as the in-memory
    study returns them."""
    units = _json.loads((folder / "samples.units.json").read_text())
    header, columns = _read_csv_columns(folder / "samples.csv")
    samples = {}
    for name in header:
        kind = units[name]["type"]
        if kind == "integer":
            samples[name] = _sample_column(kind, "integer", [int(v) for v in columns[name]])
        elif kind == "number":
            samples[name] = _np.array([float(v) if v != "" else _np.nan for v in columns[name]],
                                      dtype=float)
        else:
            samples[name] = _np.array(columns[name], dtype=object)
    header, columns = _read_csv_columns(folder / "spectra.csv")
    spectra = {}
    for name in header:
        if name == "group":
            spectra[name] = _np.array([int(v) for v in columns[name]], dtype=_np.int64)
        elif name in ("condition", "signal"):
            spectra[name] = _np.array(columns[name], dtype=object)
        else:
            spectra[name] = _np.array([float(v) if v != "" else _np.nan for v in columns[name]],
                                      dtype=float)
    summary = _json.loads((folder / "summary.json").read_text())
    return samples, units, spectra, summary, (folder / "answer.md").read_text()


def _study_result(samples, units, spectra, summary, answer, raw, as_frame):
    """What vbi.study returns, from a folder's files or from memory alike."""
    power, crossings = _tables(summary, units, raw["indicators"], as_frame)
    return {
        "samples": _frame(samples, as_frame),
        "units": units,
        "spectra": _frame(spectra, as_frame),
        "summary": summary,
        "power": power,
        "crossings": crossings,
        "answer": answer,
        "wall_time_s": raw["wall_time_s"],
    }


def study(keys=None, threads=0, progress=None, *, out=None, resume=False, overwrite=False,
          config=None, as_frame=False, max_memory=8.0, max_time=86400.0):
    """A study, as ``vbi study`` (docs/interface.md, "Studies").

    Without `out` it runs in memory: nothing is written (no journal, no resume; with
    ``ensemble.keep_histories`` the histories are returned, not written).

    With ``out=DIR`` it runs as ``vbi study --out DIR`` through the same C++ driver and writes the
    same folder, byte for byte (journal.jsonl, spectra/*.h5, plan.json, keys.json, samples.csv,
    samples.units.json, spectra.csv, power.csv, summary.json, answer.md, answer.csv; only
    manifest.json's times and hosts differ), with the command line's folder rules: a folder
    holding a study is refused (:class:`InputError`, key ``--out``, the folder untouched) unless
    ``overwrite=True`` (``--overwrite``) replaces it; ``resume=True`` (``--resume``) continues an
    interrupted study of the same plan in DIR, running only the samples its journal lacks (a folder
    without this plan is refused). The results are then read back from the folder's files.

    `keys` may hold the open study keys (``"study.axis.vehicle.speed": "15 | 20"`` or
    ``[15, 20]``, ``"study.draw.vehicle.body_mass": "normal(16200, 500)"``, ...). `threads`: 0 =
    all cores (OpenMP); the results do not depend on it. `progress(done, total)` is called after
    every chunk of samples (32 per thread) with the GIL held (with `out`, `done` counts the
    samples a resumed folder held already).

    Interruptions: an exception raised by `progress`, and Ctrl-C (KeyboardInterrupt, checked
    after every chunk), stop the study after the chunk and are raised here. With `out`, what is
    done is kept first: the finished chunks are in the journal, the outputs of the samples done
    and manifest.json (``"interrupted": true``) are written, and ``resume=True`` later continues
    the folder to the same bytes as an uninterrupted run.

    Returns a dict:

    * ``samples``: column -> numpy array, the columns of samples.csv in its order (text columns
      as object arrays; a DataFrame with ``as_frame=True``);
    * ``units``: column -> {"unit", "type", "meaning"} (samples.units.json);
    * ``spectra``: spectra.csv's long form (group, condition, signal, frequency_hz, mean, p05,
      p50, p95 of the PSD over the replicates);
    * ``summary``: summary.json as a dict (quantiles, AUCs with their CIs, crossings needed, ...);
    * ``power``: the power table, power.csv's rows with the group's label and axis values:
      ``group, label``, one column per axis (named by its key), ``signal, indicator, condition,
      change, n_crossings, auc, auc_low, auc_high, detection_rate, detection_low,
      detection_high, supported`` (bool; the empty fields of power.csv are NaN);
    * ``crossings``: the crossings needed, one row per group x indicator x changed level (the
      cells of answer.csv): ``group, label``, the axes, ``signal, indicator, condition, change,
      n_pairs, crossings_needed`` (an integer, or None / pandas NA where no number is stated),
      ``verdict`` (``detected``, ``no_change``, ``not_supported``, ``beyond_plan``,
      ``no_spread``, ``too_few``), ``answer`` (the sentence), ``crossings_estimate`` (the point
      estimate of the crossings; NaN where there is none, inf), ``effect_size`` with
      ``effect_size_low/high``, ``auc`` (rank AUC of one crossing) with ``auc_low/high``,
      ``mean_change`` with ``mean_change_low/high``, ``direction``, ``supported_crossings``
      (inf for "any"), ``replicates_needed`` (integer or None / NA);
    * ``answer``: answer.md's text (the table of crossings needed);
    * ``wall_time_s``: how long the samples took to run [s] (this session's, with `out`);
    * with `out`: ``folder`` (a pathlib.Path), ``manifest`` (manifest.json as a dict) and
      ``interrupted`` (False: an interrupted study raises);
    * ``histories`` (in memory, with ``ensemble.keep_histories``): sample index -> its sensors'
      history, column -> numpy array (a DataFrame with ``as_frame=True``), every ok sample. With
      `out` they are in the folder: :func:`read_history`.
    """
    if isinstance(threads, bool) or not isinstance(threads, _numbers.Integral):
        raise TypeError("threads must be an integer")
    if progress is not None and not callable(progress):
        raise TypeError("progress must be callable as progress(done, total)")
    if out is not None:
        import pathlib
        folder = pathlib.Path(out)
        raw = _vbi.study_folder(_keys(keys), str(folder), bool(resume), bool(overwrite),
                                int(threads), progress, config, max_memory, max_time)
        for note in raw["notes"]:
            import sys
            print(f"vbi study: {note}", file=sys.stderr)
        samples, units, spectra, summary, answer = _read_folder(folder)
        result = _study_result(samples, units, spectra, summary, answer, raw, as_frame)
        result["folder"] = folder
        result["manifest"] = _json.loads((folder / "manifest.json").read_text())
        result["interrupted"] = raw["interrupted"]
        return result
    if resume or overwrite:
        raise ValueError("resume and overwrite need out=DIR (a study folder)")
    raw = _vbi.study(_keys(keys), int(threads), progress, config, max_memory, max_time)
    samples, units = {}, {}
    for name, unit, unit_type, meaning, storage, values in raw["samples"]:
        samples[name] = _sample_column(unit_type, storage, values)
        units[name] = {"unit": unit, "type": unit_type, "meaning": meaning}
    spectra = dict(raw["spectra"])
    spectra["group"] = _np.asarray(spectra["group"]).astype(_np.int64)
    for k in ("condition", "signal"):
        spectra[k] = _np.array(spectra[k], dtype=object)
    result = _study_result(samples, units, spectra, _json.loads(raw["summary"]), raw["answer"], raw,
                        as_frame)
    if "histories" in raw:
        result["histories"] = {int(i): _frame(dict(h), as_frame) for i, h in raw["histories"].items()}
    return result


def read_history(folder, index, *, as_frame=False):
    """The kept history of sample `index` of a ``vbi study`` folder run with
    ``ensemble.keep_histories`` (its ``histories/*.h5``; docs/interface.md, "Kept histories"):
    column -> numpy array, or a DataFrame with ``as_frame=True``. Raises :class:`InputError`
    naming the folder when no file there holds it."""
    return _frame(dict(_vbi.read_history(str(folder), int(index))), as_frame)

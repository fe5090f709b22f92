"""vbi from Python: `vbi run`, `vbi modes` and `vbi ensemble` in-process.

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


def study(keys=None, threads=0, progress=None, *, config=None, as_frame=False, max_memory=8.0,
          max_time=86400.0):
    """A study, as ``vbi ensemble`` (docs/interface.md, "Studies"), in memory: nothing is written
    (no journal, no ``--resume``; with ``ensemble.keep_histories`` the histories are returned,
    not written).

    `keys` may hold the open study keys (``"study.axis.vehicle.speed": "15 | 20"`` or
    ``[15, 20]``, ``"study.draw.vehicle.body_mass": "normal(16200, 500)"``, ...). `threads`: 0 =
    all cores (OpenMP); the results do not depend on it. `progress(done, total)` is called after
    every chunk of samples (32 per thread) with the GIL held; an exception it raises (and Ctrl-C)
    stops the study after the chunk and is raised here.

    Returns a dict:

    * ``samples``: column -> numpy array, the columns of samples.csv in its order (text columns
      as object arrays; a DataFrame with ``as_frame=True``);
    * ``units``: column -> {"unit", "type", "meaning"} (samples.units.json);
    * ``spectra``: spectra.csv's long form (group, condition, signal, frequency_hz, mean, p05,
      p50, p95 of the PSD over the replicates);
    * ``summary``: summary.json as a dict (quantiles, AUCs with their CIs, crossings needed, ...);
    * ``wall_time_s``: how long the samples took to run [s];
    * ``histories`` (with ``ensemble.keep_histories``): sample index -> its sensors' history,
      column -> numpy array (a DataFrame with ``as_frame=True``), every ok sample.
    """
    if isinstance(threads, bool) or not isinstance(threads, _numbers.Integral):
        raise TypeError("threads must be an integer")
    if progress is not None and not callable(progress):
        raise TypeError("progress must be callable as progress(done, total)")
    raw = _vbi.study(_keys(keys), int(threads), progress, config, max_memory, max_time)
    samples, units = {}, {}
    for name, unit, unit_type, meaning, storage, values in raw["samples"]:
        samples[name] = _sample_column(unit_type, storage, values)
        units[name] = {"unit": unit, "type": unit_type, "meaning": meaning}
    spectra = dict(raw["spectra"])
    for k in ("condition", "signal"):
        spectra[k] = _np.array(spectra[k], dtype=object)
    out = {
        "samples": _frame(samples, as_frame),
        "units": units,
        "spectra": _frame(spectra, as_frame),
        "summary": _json.loads(raw["summary"]),
        "wall_time_s": raw["wall_time_s"],
    }
    if "histories" in raw:
        out["histories"] = {int(i): _frame(dict(h), as_frame) for i, h in raw["histories"].items()}
    return out


def read_history(folder, index, *, as_frame=False):
    """The kept history of sample `index` of a ``vbi study`` folder run with
    ``ensemble.keep_histories`` (its ``histories/*.h5``; docs/interface.md, "Kept histories"):
    column -> numpy array, or a DataFrame with ``as_frame=True``. Raises :class:`InputError`
    naming the folder when no file there holds it."""
    return _frame(dict(_vbi.read_history(str(folder), int(index))), as_frame)

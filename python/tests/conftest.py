"""Shared pieces of the vbi module's tests: the `vbi` binary of the same build (the module lives in
BUILD/python/vbi, the binary in BUILD/vbi; VBI_EXECUTABLE overrides it), and CSV readers that
keep every field's text (numbers are compared through float(text): the CLI writes shortest
round-trip numbers, so float(text) is the double it wrote)."""
import csv
import os
import pathlib
import subprocess

import pytest

import vbi

REPO = pathlib.Path(__file__).resolve().parents[2]


def _executable():
    if os.environ.get("VBI_EXECUTABLE"):
        return pathlib.Path(os.environ["VBI_EXECUTABLE"])
    return pathlib.Path(vbi.__file__).resolve().parents[2] / "vbi"


@pytest.fixture(scope="session")
def vbi_exe():
    exe = _executable()
    if not exe.is_file():
        pytest.fail(f"no vbi binary at {exe} (set VBI_EXECUTABLE)")
    return exe


def cli_args(keys):
    """--KEY VALUE for every key (values already text)."""
    args = []
    for k, v in keys.items():
        args += [f"--{k}", v]
    return args


def run_cli(exe, *args, check=True):
    r = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"vbi {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r


def read_csv(path):
    """(header, {column: [text, ...]})."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    return header, {name: [row[j] for row in rows[1:]] for j, name in enumerate(header)}


def assert_same_numbers(texts, values, what):
    """Every CLI field, read as a double, is bit for bit the module's value (NaN for an empty
    field) and its text round-trips."""
    assert len(texts) == len(values), f"{what}: {len(texts)} rows in the CSV, {len(values)} here"
    for i, (t, v) in enumerate(zip(texts, values)):
        v = float(v)
        if t == "":
            assert v != v, f"{what}[{i}]: empty in the CSV, {v!r} here"
            continue
        x = float(t)
        assert repr(x) == repr(v), f"{what}[{i}]: CLI {t}, module {v!r}"
        assert float(repr(v)) == x

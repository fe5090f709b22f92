"""vbi.study(keys, out=DIR): the folder of `vbi study --out DIR` (the same driver, the same bytes),
resumable after an interruption, the command line's folder rules; the power and crossings tables
as DataFrames, the same from a folder and in memory."""
import json
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import vbi
from conftest import assert_same_numbers, cli_args, read_csv, run_cli

# 2 damping levels x 20 roads on a class A road, a short approach: 40 samples, two chunks on one
# thread (32 + 8).
KEYS = {
    "vehicle.model": "quarter_car", "road.profile": "iso8608", "road.class": "A",
    "vehicle.start": "-5", "study.condition": "bridge.damping_ratio", "study.levels": "0 | 0.05",
    "study.labels": "healthy,damped", "study.replicates": "20",
    "study.signals": "axle1_acc,bridge_mid_acc", "study.indicators": "band_power,rms",
    "study.crossings": "1,2,4",
}
OUTPUTS = ["journal.jsonl", "plan.json", "keys.json", "samples.csv", "samples.units.json",
           "spectra.csv", "power.csv", "summary.json", "answer.md", "answer.csv"]


def folder_files(folder):
    """{relative path: bytes} of every file but manifest.json and the lock."""
    out = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, folder)
            if rel in ("manifest.json", ".vbi.lock"):
                continue
            with open(path, "rb") as f:
                out[rel] = f.read()
    return out


def h5_content(path):
    h5py = pytest.importorskip("h5py")
    out = {}
    with h5py.File(path, "r", swmr=True) as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()].tobytes())
                     if isinstance(obj, h5py.Dataset) else None)
    return out


def assert_same_folders(a, b):
    fa, fb = folder_files(a), folder_files(b)
    assert sorted(fa) == sorted(fb)
    for name in OUTPUTS:
        assert name in fa, name
    for name in fa:
        if name.endswith(".h5"):
            # HDF5 object headers hold modification times: the datasets are compared.
            assert h5_content(a / name) == h5_content(b / name), name
        else:
            assert fa[name] == fb[name], name


def assert_resume_gives_the_cli_bytes(vbi_exe, tmp_path, keys, folder):
    """resume=True finishes an interrupted folder to the CLI's bytes (the journal aside: its lines
    are in the order the samples finished)."""
    vbi.study(keys, threads=1, out=folder, resume=True)
    run_cli(vbi_exe, "study", "--out", tmp_path / "cli", "--threads", "1", *cli_args(keys))
    for name in OUTPUTS:
        if name != "journal.jsonl":
            assert (folder / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_folder_is_the_cli_folder(vbi_exe, tmp_path):
    run_cli(vbi_exe, "study", "--out", tmp_path / "cli", "--threads", "2", *cli_args(KEYS))
    out = vbi.study(KEYS, threads=2, out=tmp_path / "py")
    assert_same_folders(tmp_path / "cli", tmp_path / "py")
    manifest = json.loads((tmp_path / "py" / "manifest.json").read_text())
    assert manifest["n_done"] == 40 and manifest["interrupted"] is False
    assert out["folder"] == tmp_path / "py" and out["manifest"] == manifest
    assert out["interrupted"] is False
    assert out["answer"] == (tmp_path / "cli" / "answer.md").read_text()

    # The in-memory study gives the same results as the folder (tables, samples, summary).
    memory = vbi.study(KEYS, threads=2)
    assert memory["summary"] == out["summary"] and memory["answer"] == out["answer"]
    assert memory["units"] == out["units"]
    for what in ("samples", "spectra", "power", "crossings"):
        assert list(memory[what]) == list(out[what]), what
        for name in out[what]:
            a, b = memory[what][name], out[what][name]
            assert a.dtype == b.dtype, (what, name)
            if a.dtype == object:
                assert list(a) == list(b), (what, name)
            else:
                np.testing.assert_array_equal(a, b, err_msg=f"{what} {name}")


def test_resume_after_an_interruption_gives_the_same_bytes(tmp_path):
    whole = tmp_path / "whole"
    vbi.study(KEYS, threads=1, out=whole)

    calls = []

    def stop_after_the_first_chunk(done, total):
        calls.append((done, total))
        raise KeyboardInterrupt

    part = tmp_path / "part"
    with pytest.raises(KeyboardInterrupt):
        vbi.study(KEYS, threads=1, out=part, progress=stop_after_the_first_chunk)
    assert calls == [(32, 40)]
    manifest = json.loads((part / "manifest.json").read_text())
    assert manifest["interrupted"] is True and manifest["n_done"] == 32
    assert manifest["missing_indices"] != ""
    assert len((part / "journal.jsonl").read_text().splitlines()) == 32
    assert (part / "samples.csv").is_file()  # the outputs of what is done

    calls.clear()
    out = vbi.study(KEYS, threads=1, out=part, resume=True,
                    progress=lambda done, total: calls.append((done, total)))
    assert calls == [(40, 40)]  # only the 8 samples left ran
    assert out["manifest"]["n_done"] == 40 and out["manifest"]["interrupted"] is False
    # The resumed folder has a second session's spectra file: its outputs are the whole run's.
    for name in OUTPUTS:
        if name != "journal.jsonl":
            assert (part / name).read_bytes() == (whole / name).read_bytes(), name
    journal = sorted((part / "journal.jsonl").read_text().splitlines(),
                     key=lambda line: json.loads(line)["index"])
    assert len(journal) == 40
    assert sorted(os.listdir(part / "spectra")) == ["main.1.h5", "main.2.h5"]


def test_sigint_keeps_what_is_done_and_resume_continues(vbi_exe, tmp_path):
    """Ctrl-C (SIGINT to the process) during vbi.study(out=...): KeyboardInterrupt after the
    chunk, the chunk in the journal; resume=True finishes the folder as the CLI would."""
    keys = dict(KEYS, **{"study.replicates": "200"})  # 400 samples: 13 chunks on one thread
    folder = tmp_path / "py"
    script = textwrap.dedent(f"""
        import os, signal, vbi
        def progress(done, total):
            if done == 32:
                os.kill(os.getpid(), signal.SIGINT)
        try:
            vbi.study({keys!r}, threads=1, out={str(folder)!r}, progress=progress)
        except KeyboardInterrupt:
            print("interrupted")
    """)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                       env=dict(os.environ), timeout=600)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "interrupted"
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["interrupted"] is True
    # Stopped after the chunk that saw the signal (the next one: the signal arrives within the
    # callback of chunk 1 and is seen after chunk 2 at the latest).
    assert 32 <= manifest["n_done"] <= 64, manifest["n_done"]

    assert_resume_gives_the_cli_bytes(vbi_exe, tmp_path, keys, folder)


def test_kill_9_keeps_the_journal_and_resume_gives_the_cli_bytes(vbi_exe, tmp_path):
    """A Python process killed with SIGKILL during vbi.study(out=...) (no handler runs): the
    chunks already in the journal stay; resume=True finishes the folder to the CLI's bytes."""
    keys = dict(KEYS, **{"study.replicates": "200"})  # 400 samples: 13 chunks on one thread
    folder = tmp_path / "py"
    script = textwrap.dedent(f"""
        import os, signal, vbi
        def progress(done, total):
            if done >= 64:
                os.kill(os.getpid(), signal.SIGKILL)
        vbi.study({keys!r}, threads=1, out={str(folder)!r}, progress=progress)
    """)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                       env=dict(os.environ), timeout=600)
    assert r.returncode == -signal.SIGKILL, r.stderr
    lines = (folder / "journal.jsonl").read_bytes().count(b"\n")
    assert 64 <= lines < 400, lines
    assert not (folder / "summary.json").exists()  # killed before any output was written

    assert_resume_gives_the_cli_bytes(vbi_exe, tmp_path, keys, folder)


def test_a_folder_holding_another_study_is_refused(vbi_exe, tmp_path):
    folder = tmp_path / "study"
    vbi.study(KEYS, threads=2, out=folder)
    before = folder_files(folder)
    other = dict(KEYS, **{"study.levels": "0 | 0.02"})
    r = run_cli(vbi_exe, "study", "--out", folder, *cli_args(other), check=False)
    assert r.returncode == 2
    with pytest.raises(vbi.InputError) as info:
        vbi.study(other, out=folder)
    assert "vbi: error: " + str(info.value) == r.stderr.strip()
    assert info.value.key == "--out" and "holds a study" in str(info.value)
    assert "--overwrite" in str(info.value)
    # resume=True with another plan is refused too, as --resume is.
    r = run_cli(vbi_exe, "study", "--out", folder, "--resume", *cli_args(other), check=False)
    with pytest.raises(vbi.InputError) as info:
        vbi.study(other, out=folder, resume=True)
    assert "vbi: error: " + str(info.value) == r.stderr.strip()
    assert info.value.key == "--resume"
    assert folder_files(folder) == before  # untouched
    with pytest.raises(vbi.InputError, match="^overwrite"):
        vbi.study(other, out=folder, resume=True, overwrite=True)
    with pytest.raises(vbi.InputError, match="nothing to resume"):
        vbi.study(KEYS, out=tmp_path / "none", resume=True)
    with pytest.raises(ValueError, match="out=DIR"):
        vbi.study(KEYS, resume=True)
    # overwrite=True replaces it, as --overwrite does.
    out = vbi.study(other, threads=2, out=folder, overwrite=True)
    assert out["summary"]["condition"]["values"] == ["0", "0.02"]
    assert json.loads((folder / "plan.json").read_text())["study.levels"] == "0 | 0.02"


def test_tables_are_power_csv_and_answer_csv(tmp_path):
    pandas = pytest.importorskip("pandas")
    keys = dict(KEYS, **{"study.axis.vehicle.speed": "15 | 20", "study.replicates": "10"})
    out = vbi.study(keys, threads=2, out=tmp_path, as_frame=True)
    power, crossings = out["power"], out["crossings"]
    assert isinstance(power, pandas.DataFrame) and isinstance(crossings, pandas.DataFrame)
    assert list(power) == [
        "group", "label", "vehicle.speed", "signal", "indicator", "condition", "change",
        "n_crossings", "auc", "auc_low", "auc_high", "detection_rate", "detection_low",
        "detection_high", "supported"]
    assert list(crossings) == [
        "group", "label", "vehicle.speed", "signal", "indicator", "condition", "change",
        "n_pairs", "crossings_needed", "verdict", "answer", "crossings_estimate", "effect_size",
        "effect_size_low",
        "effect_size_high", "auc", "auc_low", "auc_high", "mean_change", "mean_change_low",
        "mean_change_high", "direction", "supported_crossings", "replicates_needed"]
    assert str(crossings["crossings_needed"].dtype) == "Int64"
    assert str(crossings["replicates_needed"].dtype) == "Int64"
    assert power["supported"].dtype == bool

    # power.csv, row for row (power's extra columns: the group's label and axis values).
    header, columns = read_csv(tmp_path / "power.csv")
    assert header == [c for c in power if c not in ("label", "vehicle.speed")]
    assert len(power) == len(columns["group"]) == 2 * 4 * 1 * 3  # groups x indicators x levels x n
    for name in header:
        if name in ("signal", "indicator", "condition"):
            assert list(power[name]) == columns[name], name
        elif name in ("group", "n_crossings"):
            assert list(power[name]) == [int(v) for v in columns[name]], name
        elif name == "supported":
            assert list(power[name]) == [v == "1" for v in columns[name]]
        else:
            assert_same_numbers(columns[name], list(power[name]), f"power {name}")
    assert sorted(set(power["vehicle.speed"])) == [15.0, 20.0]
    assert set(power["label"]) == {"vehicle.speed=15", "vehicle.speed=20"}

    # answer.csv: a cell per crossings row, the number or the verdict's name.
    header, columns = read_csv(tmp_path / "answer.csv")
    assert len(crossings) == (len(header) - 1) * len(columns["indicator"])
    for row in crossings.itertuples(index=False):
        r = columns["indicator"].index(f"{row.signal}_{row.indicator}")
        cell = columns[f"{row.label} | {row.condition}"][r]
        if row.verdict == "detected":
            assert cell == str(row.crossings_needed)
        else:
            assert cell == row.verdict and pandas.isna(row.crossings_needed)

    # The same tables from the in-memory study.
    memory = vbi.study(keys, threads=2, as_frame=True)
    pandas.testing.assert_frame_equal(memory["power"], power)
    pandas.testing.assert_frame_equal(memory["crossings"], crossings)
    pandas.testing.assert_frame_equal(memory["samples"], out["samples"])

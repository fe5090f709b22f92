"""vbi.study against `vbi ensemble`: samples.csv, spectra.csv and summary.json, the open study
keys, the progress callback."""
import json

import numpy as np
import pytest

import vbi
from conftest import assert_same_numbers, cli_args, read_csv, run_cli

# 2 damping levels x 3 roads, with a speed scatter and sensor noise (random streams per sample).
STUDY = {
    "vehicle.model": "quarter_car", "road.profile": "iso8608", "vehicle.start": "-20",
    "study.condition": "bridge.damping_ratio", "study.levels": "0 | 0.05",
    "study.labels": "healthy,damped", "study.replicates": "3",
    "study.signals": "axle1_acc,bridge_mid_acc",
    "study.indicators": "band_power,rms,peak_frequency",
    "study.scatter.vehicle.speed": "normal(0, 0.5)", "study.noise.acc": "0.01",
    "study.crossings": "1,2",
}


def compare_with_cli(out, folder):
    header, columns = read_csv(folder / "samples.csv")
    assert list(out["samples"]) == header
    units = json.loads((folder / "samples.units.json").read_text())
    assert out["units"] == units
    for name in header:
        values = out["samples"][name]
        if units[name]["type"] == "text":
            assert list(values) == columns[name], name
        elif units[name]["type"] == "integer":
            assert [int(t) for t in columns[name]] == [int(v) for v in values], name
        else:
            assert_same_numbers(columns[name], values, f"samples {name}")

    header, columns = read_csv(folder / "spectra.csv")
    assert list(out["spectra"]) == header
    for name in header:
        if name in ("condition", "signal"):
            assert list(out["spectra"][name]) == columns[name]
        else:
            assert_same_numbers(columns[name], out["spectra"][name], f"spectra {name}")

    summary = json.loads((folder / "summary.json").read_text())
    assert "wall_time_s" not in summary  # run times are in manifest.json
    assert out["wall_time_s"] >= 0
    assert out["summary"] == summary


def test_study_equals_cli(vbi_exe, tmp_path):
    run_cli(vbi_exe, "ensemble", "--out", tmp_path, "--threads", "2", *cli_args(STUDY))
    out = vbi.study(STUDY, threads=2)
    assert len(out["samples"]["index"]) == 6
    assert list(out["samples"]["condition"]) == ["healthy"] * 3 + ["damped"] * 3
    assert list(out["samples"]["status"]) == ["ok"] * 6
    compare_with_cli(out, tmp_path)


def test_open_axis_as_a_list_and_python_values(vbi_exe, tmp_path):
    cli = {**STUDY, "study.axis.vehicle.speed": "15 | 20", "study.replicates": "2"}
    run_cli(vbi_exe, "ensemble", "--out", tmp_path, "--threads", "1", *cli_args(cli))
    py = {**STUDY, "study.axis.vehicle.speed": [15, 20], "study.levels": [0, 0.05],
          "study.replicates": 2, "study.labels": ["healthy", "damped"]}
    out = vbi.study(py, threads=1)
    assert list(out["samples"]["vehicle.speed"]) == [15.0] * 4 + [20.0] * 4
    compare_with_cli(out, tmp_path)


def test_results_do_not_depend_on_threads():
    a = vbi.study(STUDY, threads=1)["samples"]
    b = vbi.study(STUDY, threads=2)["samples"]
    for name in a:
        if a[name].dtype == object:
            assert list(a[name]) == list(b[name])
        else:
            np.testing.assert_array_equal(a[name], b[name])


def test_progress_is_called_with_increasing_counts():
    keys = {"vehicle.model": "quarter_car", "road.profile": "iso8608",
            "study.condition": "bridge.damping_ratio", "study.levels": [0, 0.05],
            "study.replicates": 20, "study.crossings": [1]}
    calls = []
    out = vbi.study(keys, threads=1, progress=lambda done, total: calls.append((done, total)))
    # chunks of 32 samples per thread: 40 samples report after 32 and after 40
    assert calls == [(32, 40), (40, 40)]
    assert len(out["samples"]["index"]) == 40


def test_an_exception_in_progress_stops_the_study():
    keys = {"vehicle.model": "quarter_car", "road.profile": "iso8608", "study.levels": [0, 0.05],
            "study.replicates": 40, "study.condition": "bridge.damping_ratio"}
    calls = []

    def progress(done, total):
        calls.append(done)
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        vbi.study(keys, threads=1, progress=progress)
    assert calls == [32]  # stopped after the first chunk of 80


def test_study_errors_name_the_key(vbi_exe, tmp_path):
    for keys, key in [
        ({"study.axis.vehicle.colour": "1 | 2"}, "study.axis.vehicle.colour"),
        ({"study.condition": "bridge.damping_ratio", "study.levels": "0"}, "study.levels"),
        ({"study.replicates": "0"}, "study.replicates"),
        ({"ensemble.signals": "wheel_spin"}, "ensemble.signals"),
        ({"study.replicates": "3"}, "study.replicates"),  # a smooth road: copies
        ({"study.axis.road.class": "A | B"}, "study.axis.road.class"),  # a smooth road
    ]:
        r = run_cli(vbi_exe, "ensemble", "--out", tmp_path / "never", *cli_args(keys),
                    check=False)
        assert r.returncode == 2, (keys, r.stderr)
        with pytest.raises(ValueError) as info:
            vbi.study(keys)
        assert "vbi: error: " + str(info.value) == r.stderr.strip()
        assert str(info.value).startswith(key), (key, str(info.value))
    with pytest.raises(ValueError, match="^threads"):
        vbi.study({}, threads=-1)


def test_as_frame():
    pandas = pytest.importorskip("pandas")
    out = vbi.study(STUDY, as_frame=True)
    assert isinstance(out["samples"], pandas.DataFrame) and len(out["samples"]) == 6


def test_kept_histories_in_memory_and_from_a_study_folder(vbi_exe, tmp_path):
    """ensemble.keep_histories: vbi.study returns every ok sample's history; a `vbi study`
    folder's HDF5 histories read back (vbi.read_history) with the same values."""
    keys = dict(STUDY, **{"ensemble.keep_histories": "true"})
    run_cli(vbi_exe, "study", "--out", tmp_path, "--threads", "2", *cli_args(keys))
    out = vbi.study(keys, threads=2)
    assert sorted(out["histories"]) == list(range(6))
    for i in range(6):
        from_file = vbi.read_history(tmp_path, i)
        in_memory = out["histories"][i]
        assert list(from_file) == list(in_memory) and list(from_file)[:2] == ["t", "x_front"]
        for name in from_file:
            assert np.array_equal(from_file[name], in_memory[name]), (i, name)
    frame = vbi.read_history(tmp_path, 3, as_frame=True)
    assert frame.shape == (len(out["histories"][3]["t"]), len(out["histories"][3]))
    with pytest.raises(vbi.InputError, match="no kept history"):
        vbi.read_history(tmp_path, 99)
    assert "histories" not in vbi.study(STUDY, threads=1)


def test_kept_history_checksum_as_documented_and_damage_refused(vbi_exe, tmp_path):
    """A kept history's `crc32` attribute is zlib.crc32 of its values as little-endian float64
    (docs/interface.md, Files); a history whose stored bytes were overwritten fails it and is not
    read."""
    h5py = pytest.importorskip("h5py")
    import zlib
    keys = dict(STUDY, **{"ensemble.keep_histories": "true",
                          "ensemble.history_compression": "0"})
    run_cli(vbi_exe, "study", "--out", tmp_path, "--threads", "1", *cli_args(keys))
    path = sorted((tmp_path / "histories").glob("*.h5"))[0]
    with h5py.File(path, "r") as f:
        name = sorted(f)[0]
        values = f[name][:]
        assert int(f[name].attrs["crc32"]) == zlib.crc32(values.astype("<f8").tobytes())
        index = int(f[name].attrs["index"])
        offset = f[name].id.get_chunk_info(0).byte_offset
    with open(path, "r+b") as f:
        f.seek(offset + 8 * values.shape[1] * 10)  # a value of the eleventh row
        f.write(np.float64(1.5).tobytes())
    with pytest.raises(vbi.InputError, match="fails its checksum"):
        vbi.read_history(tmp_path, index)

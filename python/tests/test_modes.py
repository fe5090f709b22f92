"""vbi.modes against `vbi modes`."""
import numpy as np
import pytest

import vbi
from conftest import cli_args, run_cli


@pytest.mark.parametrize("cli_keys, py_keys, count", [
    ({}, {}, 6),
    ({"bridge.spans": "10,12", "bridge.elements_per_span": "8", "bridge.damage": "4:6:0.7"},
     {"bridge.spans": [10, 12], "bridge.elements_per_span": 8, "bridge.damage": "4:6:0.7"}, 10),
])
def test_modes_equal_cli(cli_keys, py_keys, count, vbi_exe):
    r = run_cli(vbi_exe, "modes", "--count", count, *cli_args(cli_keys))
    lines = r.stdout.strip().splitlines()
    assert lines[0] == "mode,frequency_hz"
    cli = [float(line.split(",")[1]) for line in lines[1:]]
    f = vbi.modes(py_keys, count=count)
    assert isinstance(f, np.ndarray) and f.dtype == np.float64 and len(f) == count
    assert [repr(x) for x in f] == [repr(x) for x in cli]


def test_modes_default_count_and_seed_f1():
    f = vbi.modes({})
    assert len(f) == 6 and np.all(np.diff(f) > 0)
    assert abs(f[0] - 5.655) < 1e-3  # the seed bridge's f1 (docs/theory.md §2.2)


def test_modes_errors(vbi_exe):
    with pytest.raises(ValueError, match=r"^bridge\.spans"):
        vbi.modes({"bridge.spans": "-15"})
    with pytest.raises(ValueError, match=r"^count = '1000': the mesh has"):
        vbi.modes({"bridge.elements_per_span": 2}, count=1000)
    with pytest.raises(ValueError, match=r"^count"):
        vbi.modes({}, count=0)


def test_mode_shapes_equal_cli_file_and_sine_modes(tmp_path, vbi_exe):
    """`vbi.mode_shapes` and `vbi modes --shapes FILE` agree; the simply supported beam's shapes
    are sin(n pi x / L) at the nodes (scaled to a peak of 1) and the modal mass is mu L / 2."""
    path = tmp_path / "shapes.csv"
    r = run_cli(vbi_exe, "modes", "--count", "3", "--shapes", str(path))
    lines = r.stdout.strip().splitlines()
    assert lines[0] == "mode,frequency_hz,modal_mass_kg"
    out = vbi.mode_shapes({}, count=3)
    assert [repr(x) for x in out["frequencies_hz"]] == [line.split(",")[1] for line in lines[1:]]
    table = np.genfromtxt(path, delimiter=",", names=True)
    x = out["shapes"]["x_m"]
    assert np.array_equal(table["x_m"], x)
    for n in (1, 2, 3):
        w = out["shapes"][f"mode{n}_disp"]
        assert np.array_equal(table[f"mode{n}_disp"], w)
        exact = np.sin(n * np.pi * x / 15.0)
        # Scaled as vbi's shape at vbi's own peak: mode 2 has two peaks of equal size, and which
        # one a sine evaluation rounds larger depends on the machine's libm (numpy 1.24 with
        # AVX-512 gives 0.9999999999999999 at x = 3.75 m and -1.0 at 11.25 m).
        peak = np.argmax(np.abs(w))
        exact *= w[peak] / exact[peak]
        # The nodal values of the Hermite modes: within 1e-5 of the exact shapes (20 elements).
        assert np.max(np.abs(w - exact)) < 1e-5
        # Consistent-mass FE modes: measured 1.4e-4 for mode 3 at 20 elements.
        assert abs(out["modal_mass_kg"][n - 1] / (28125 * 15 / 2) - 1) < 1e-3


def test_mode_shapes_of_a_cantilever_have_a_clamped_root():
    out = vbi.mode_shapes({"bridge.supports": "0:clamped"}, count=2)
    s = out["shapes"]
    assert s["mode1_disp"][0] == 0 and s["mode1_rot"][0] == 0
    assert abs(s["mode1_disp"][-1] - 1.0) < 1e-15  # the tip carries the largest deflection
    # Modal mass of the first cantilever mode at unit tip deflection: mu L / 4.
    assert abs(out["modal_mass_kg"][0] / (28125 * 15 / 4) - 1) < 1e-4

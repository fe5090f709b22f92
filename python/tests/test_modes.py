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
    assert abs(f[0] - 5.655) < 1e-3  # the seed bridge's f1 (README)


def test_modes_errors(vbi_exe):
    with pytest.raises(ValueError, match=r"^bridge\.spans"):
        vbi.modes({"bridge.spans": "-15"})
    with pytest.raises(ValueError, match=r"^count = '1000': the mesh has"):
        vbi.modes({"bridge.elements_per_span": 2}, count=1000)
    with pytest.raises(ValueError, match=r"^count"):
        vbi.modes({}, count=0)

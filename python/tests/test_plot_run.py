"""scripts/plot_run.py on a `vbi run` folder: PNG and PDF figures of the histories and the spectra."""
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402

from conftest import REPO, run_cli  # noqa: E402

SCRIPT = REPO / "scripts" / "plot_run.py"


def test_plot_run_writes_the_figures(vbi_exe, tmp_path):
    run_dir = tmp_path / "run"
    run_cli(vbi_exe, "run", "--out", run_dir, "--vehicle.model", "quarter_car",
            "--road.profile", "iso8608", "--vehicle.start", "-10",
            "--output.psd", "axle1_acc,bridge_mid_acc,contact1_force")
    r = subprocess.run(["/usr/bin/python3", str(SCRIPT), str(run_dir)], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    names = ["histories.png", "histories.pdf", "spectra.png", "spectra.pdf"]
    for name in names:
        path = run_dir / name
        assert path.is_file(), name
        assert path.stat().st_size > 10_000, (name, path.stat().st_size)
        assert str(path) in r.stderr
    # 10 in wide at 150 dpi; quarter car: five panels of 2.2 in + 0.8 in (bridge acc, bridge
    # disp, vehicle acc, vehicle disp and road, contact force); RGBA.
    image = matplotlib.image.imread(run_dir / "histories.png")
    assert image.shape == (1770, 1500, 4)
    assert image.std() > 0.05  # not a blank canvas
    spectra = matplotlib.image.imread(run_dir / "spectra.png")
    assert spectra.shape == (1110, 1500, 4)  # two units (m/s^2, N): 2 x 3.2 in + 1 in


def test_plot_run_without_psd_and_with_out(vbi_exe, tmp_path):
    run_dir, figures = tmp_path / "run", tmp_path / "figures"
    run_cli(vbi_exe, "run", "--out", run_dir, "--vehicle.model", "moving_force")
    r = subprocess.run(["/usr/bin/python3", str(SCRIPT), str(run_dir), "--out", str(figures)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in figures.iterdir()) == ["histories.pdf", "histories.png"]
    # moving force: the bridge's two panels only
    assert matplotlib.image.imread(figures / "histories.png").shape == (780, 1500, 4)


def test_plot_run_refuses_a_folder_without_outputs(tmp_path):
    r = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path)], capture_output=True,
                       text=True)
    assert r.returncode != 0 and "not a `vbi run` output folder" in r.stderr

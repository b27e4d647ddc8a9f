# The Python solve and `girdle solve` run the same library function: the default abduction
# gives the same summary.json (timings aside) and the same tables.
import json
import subprocess

import numpy as np
import pytest

TIMINGS = {"solve_seconds", "total_seconds"}


@pytest.fixture(scope="module")
def cli_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("solve")
    subprocess.run([cli, "solve", "--out", str(out), "--quiet"], check=True)
    return out


def read_csv(path):
    with open(path) as f:
        labels = f.readline().strip().split(",")
    return labels, np.loadtxt(path, delimiter=",", skiprows=1)


def test_summary_matches_cli(default_results, cli_run):
    cli_summary = json.loads((cli_run / "summary.json").read_text())
    py_summary = default_results.summary
    # "run" records the model and motion as they were given: a Python solve of Model and
    # Motion objects names the model and says the motion was an object.
    assert set(cli_summary) == set(py_summary)
    assert py_summary["run"] == dict(cli_summary["run"], motion="(a Motion object)")
    for key in set(cli_summary) - TIMINGS - {"run"}:
        c, p = cli_summary[key], py_summary[key]
        if isinstance(c, dict):
            assert c.keys() == p.keys(), key
            for k in c:
                assert p[k] == pytest.approx(c[k], rel=1e-9, abs=1e-9), (key, k)
        elif isinstance(c, float):
            assert p == pytest.approx(c, rel=1e-9, abs=1e-12), key
        else:
            assert p == c, key


def test_tables_match_cli(default_results, cli_run):
    r = default_results
    labels, act = read_csv(cli_run / "activations.csv")
    assert labels == ["time"] + r.segment_names
    np.testing.assert_allclose(act[:, 0], r.time, rtol=0, atol=1e-9)
    np.testing.assert_allclose(act[:, 1:], r.activations, rtol=1e-8, atol=1e-9)
    _, forces = read_csv(cli_run / "forces.csv")
    np.testing.assert_allclose(forces[:, 1:], r.forces, rtol=1e-8, atol=1e-6)
    labels, bw = read_csv(cli_run / "reactions_BW.csv")
    gh = labels.index("GH_fx")
    np.testing.assert_allclose(bw[:, gh:gh + 3], r.reactions_BW[:, r.joint("GH"), :], rtol=1e-8, atol=1e-6)
    np.testing.assert_allclose(bw[:, gh + 3], r.joint_force_BW("GH"), rtol=1e-8, atol=1e-6)


def test_opensim_model_solves_as_the_cli(cli, source_dir, tmp_path):
    # arm26 with its IK coordinates and OpenSim's cost (Σa²): the same static optimisation as
    # `girdle solve --model arm26.osim`, and the same numbers.
    import girdle
    data = source_dir / "tests" / "data" / "opensim-arm26"
    osim, ik = str(data / "arm26.osim"), str(data / "arm26_InverseKinematics.mot")
    subprocess.run([cli, "solve", "--model", osim, "--motion", ik, "--objective", "activation2",
                    "--out", str(tmp_path), "--quiet", "--no-report"], check=True)
    r = girdle.solve(osim, ik, objective="activation2")
    assert r.success and len(r.segment_names) == 6
    labels, act = read_csv(tmp_path / "activations.csv")
    assert labels == ["time"] + r.segment_names
    np.testing.assert_allclose(act[:, 0], r.time, rtol=0, atol=1e-9)
    np.testing.assert_allclose(act[:, 1:], r.activations, rtol=1e-8, atol=1e-9)
    assert r.summary["reserves_max"] == 0.0 and r.activations.min() >= -1e-9
    # OpenSim's low-pass and time range go through opensim_motion.
    m = girdle.opensim_motion(osim, ik, lowpass_hz=6, time_range=(0.1, 0.5))
    assert m.frames > 3 and abs(m.time[0] - 0.1) < 1e-5  # the file's sample nearest 0.1 s
    with pytest.raises(ValueError, match="coordinates file"):
        girdle.solve(osim)


def test_result_folder_matches_cli(cli_run, tmp_path):
    # solve(out=...) writes the folder with the CLI's writer: the same files, byte for byte
    # (timings and the folder's own path aside).
    import girdle
    import re
    out = tmp_path / "py"
    girdle.solve("quental2012", "abduction", out=out)
    names = sorted(p.name for p in cli_run.iterdir())
    assert names == sorted(p.name for p in out.iterdir())
    timing = re.compile(r'"(solve_seconds|total_seconds|seconds|cpu_seconds)": [-0-9.e+]+|'
                        r'<th>solve time \(s\)</th><td class="num">[-0-9.e+]+</td>')
    for name in names:
        a = timing.sub("T", (cli_run / name).read_text().replace(str(cli_run), "DIR"))
        b = timing.sub("T", (out / name).read_text().replace(str(out), "DIR"))
        assert a == b, name

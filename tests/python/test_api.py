# The Python API: shapes and names, summary keys, pickling, errors.
import pickle
import subprocess

import numpy as np
import pytest

import girdle

SUMMARY_KEYS = {"status", "success", "mode", "objective_kind", "frames", "variables", "equality_constraints",
                "inequality_constraints", "objective", "iterations", "max_equation_residual",
                "min_gh_stability_margin", "max_gh_utilisation", "min_st_compression_N", "solve_seconds",
                "total_seconds", "body_weight_N", "reserves_max", "peak_muscle_force_N", "peak_reaction_BW",
                "disabled_segments", "segment_muscle", "muscle_work_J", "linear_solver", "linear_solver_notes",
                "glenoid_frame", "failed_frames", "acceptable_frames", "body_mass_kg", "peak_reaction_N", "run",
                "reserve_refinement", "infeasibility"}


def test_model_names(model):
    assert "quental2012" in girdle.builtin_models()
    assert model.name == "quental2012"
    assert len(model.segment_names) == 37 and "SUPR" in model.segment_names and "DLTa" in model.segment_names
    assert len(model.body_names) == 7
    assert "GH" in model.joint_names


def test_motion(model):
    m = girdle.abduction(model, start_deg=20, end_deg=60, duration_s=1.0, rate_hz=10)
    assert m.frames == 11 and m.time.shape == (11,)
    assert m.time[-1] == pytest.approx(1.0)


def test_shapes_and_names(default_results):
    r = default_results
    F, m, J = 141, 37, len(r.joint_names)
    assert r.success and r.status == "optimal"
    assert r.time.shape == (F,)
    for name in ("activations", "forces", "forces_active", "forces_passive"):
        assert getattr(r, name).shape == (F, m), name
    assert len(r.segment_names) == m and r.segment_names[r.segment("DLTa")] == "DLTa"
    assert r.reserves.shape == (F, len(r.reserve_names)) and len(r.reserve_names) == 15
    assert r.reactions_N.shape == (F, J, 6) and r.reactions_BW.shape == (F, J, 3)
    assert len(r.joint_kinds) == J
    np.testing.assert_allclose(r.forces, r.forces_active + r.forces_passive, rtol=0, atol=1e-9)
    assert np.all(r.activations >= -1e-9) and np.all(r.activations <= 1 + 1e-9)
    gh = r.joint("GH")
    bw = r.summary["body_weight_N"]
    np.testing.assert_allclose(r.reactions_BW[:, gh, :], r.reactions_N[:, gh, :3] / bw * 100, rtol=1e-12)
    assert r.joint_force_BW("GH").max() == pytest.approx(r.summary["peak_reaction_BW"]["GH"], rel=1e-12)
    assert r.failed_frames == []


def test_lengths_work_body_frame_and_diagnostics(default_results):
    r = default_results
    F, m, J = 141, 37, len(r.joint_names)
    assert r.muscle_lengths.shape == (F, m) and r.muscle_velocities.shape == (F, m)
    assert np.all(r.muscle_lengths > 0.01)
    # v = dl/dt: the trapezoidal integral of the velocity is the length change, to O(h²).
    dl = np.trapz(r.muscle_velocities, r.time, axis=0)
    np.testing.assert_allclose(dl, r.muscle_lengths[-1] - r.muscle_lengths[0], atol=2e-4)
    assert r.muscle_work_J.shape == (m, 3)
    np.testing.assert_allclose(r.muscle_work_J[:, 0] + r.muscle_work_J[:, 1], r.muscle_work_J[:, 2], atol=1e-9)
    dlta = r.segment("DLTa")
    assert r.muscle_work_J[dlta, 2] == pytest.approx(r.summary["muscle_work_J"]["DLTa"]["net"], rel=1e-12)
    # Body-frame wrenches are the global ones rotated: same magnitudes.
    assert r.reactions_body_frame.shape == (F, J, 6)
    np.testing.assert_allclose(np.linalg.norm(r.reactions_body_frame[:, :, :3], axis=2),
                               np.linalg.norm(r.reactions_N[:, :, :3], axis=2), rtol=1e-10, atol=1e-9)
    assert r.frame_status == ["optimal"] * F and all(r.frame_within_tolerance)
    assert r.frame_max_residual.shape == (F,) and r.frame_max_residual.max() < 1e-6
    assert r.frame_max_reserve.max() == pytest.approx(r.summary["reserves_max"], rel=1e-9)
    assert r.frame_diagnostics == {}
    assert len(r.solves) == 1 and r.solves[0]["status"] == "optimal" and r.solves[0]["iterations"] > 0


def test_failed_frames_come_with_diagnostics(model):
    # Without the deltoid, the supraspinatus and reserves nothing holds the arm up at 90°.
    arm_up = girdle.abduction(model, start_deg=85, end_deg=90, duration_s=0.2, rate_hz=10)
    lifters = [s for s in model.segment_names if s.startswith(("DLT", "SUPR", "INFS", "CRCB", "PMJ", "BIC", "TRI"))]
    r = girdle.solve(model, arm_up, reserves=False, disabled_segments=lifters)
    assert not r.success and r.failed_frames
    for t in r.failed_frames:
        assert r.frame_status[t] != "optimal" or not r.frame_within_tolerance[t]
        d = r.frame_diagnostics[t]
        assert d["largest_residuals"], d
        label, value = d["largest_residuals"][0]
        assert isinstance(label, str) and label and abs(value) > 1e-6
        assert set(d) == {"largest_residuals", "muscles_at_lower", "muscles_at_upper", "violated_inequalities",
                          "violated_coupling", "active_reserves", "from_fallback"}


def test_summary_keys(default_results):
    s = default_results.summary
    assert set(s) == SUMMARY_KEYS
    assert s["frames"] == 141 and s["mode"] == "global" and s["objective_kind"] == "energy"
    assert s["linear_solver"] == ["schur"] and s["linear_solver_notes"] == []
    assert s["reserve_refinement"] == "not_needed"
    assert len(s["peak_muscle_force_N"]) == 37
    assert len(s["segment_muscle"]) == 37 and s["segment_muscle"]["DLTa"] == "deltoid"
    dlta = default_results.forces[:, default_results.segment("DLTa")]
    assert s["peak_muscle_force_N"]["DLTa"] == pytest.approx(dlta.max(), rel=1e-12)


def test_pickle_round_trip(default_results):
    r = pickle.loads(pickle.dumps(default_results))
    assert isinstance(r, girdle.Results)
    assert r.summary == default_results.summary
    assert r.segment_names == default_results.segment_names and r.joint_names == default_results.joint_names
    for name in ("time", "activations", "forces", "reserves", "reactions_N", "reactions_BW"):
        np.testing.assert_array_equal(getattr(r, name), getattr(default_results, name))


def test_broken_model_file_raises_cli_message(tmp_path, source_dir, cli):
    text = (source_dir / "models" / "quental2012.yaml").read_text().splitlines(keepends=True)
    line = next(i for i, t in enumerate(text) if "mass_kg: 0.94898" in t)  # the Scapula's mass
    text[line] = text[line].replace("0.94898", "-1.0")
    bad = tmp_path / "bad.yaml"
    bad.write_text("".join(text))
    with pytest.raises(girdle.ModelError) as err:
        girdle.load_model(str(bad))
    message = str(err.value)
    assert "body Scapula" in message and "mass_kg" in message and f"line {line + 1}" in message
    cli_run = subprocess.run([cli, "model", "check", str(bad)], capture_output=True, text=True)
    assert cli_run.returncode == 2
    assert cli_run.stderr.strip() == "girdle: model error: " + message
    assert isinstance(err.value, ValueError)


def test_bad_options_raise(model):
    short = girdle.abduction(model, duration_s=0.2, rate_hz=10)
    with pytest.raises(ValueError, match="unknown objective 'fast'"):
        girdle.solve(model, short, objective="fast")
    with pytest.raises(ValueError, match="unknown mode"):
        girdle.solve(model, short, mode="sideways")
    with pytest.raises(girdle.SharingProblemError, match="no muscle segment named 'XYZ'"):
        girdle.solve(model, short, disabled_segments=["XYZ"])
    with pytest.raises(ValueError, match="body-mass-kg"):
        girdle.solve(model, short, body_mass_kg=0)
    with pytest.raises(girdle.MotionError, match="plane of elevation"):
        girdle.abduction(model, plane="upwards")
    with pytest.raises(girdle.StorageError, match="cannot open the file"):
        girdle.read_motion("/nonexistent/motion.sto", model)


def test_disabled_segment_carries_no_force(model):
    short = girdle.abduction(model, start_deg=40, end_deg=60, duration_s=0.5, rate_hz=10)
    r = girdle.solve(model, short, disabled_segments=["SUPR"])
    assert r.success
    i = r.segment("SUPR")
    assert np.all(r.activations[:, i] == 0.0) and np.all(r.forces[:, i] == 0.0)
    assert r.summary["disabled_segments"] == ["SUPR"]


def solve_short(end_deg):
    # A worker process: the model is loaded there (a Model does not pickle; Results do).
    model = girdle.load_model("quental2012")
    return girdle.solve(model, girdle.abduction(model, start_deg=30, end_deg=end_deg, duration_s=0.2, rate_hz=10))


def test_process_pool():
    from concurrent.futures import ProcessPoolExecutor
    with ProcessPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(solve_short, [50.0, 70.0]))
    assert [r.success for r in results] == [True, True]
    assert results[0].time.shape == (3,) and results[1].activations.shape == (3, 37)


def test_linear_solvers_agree(model, default_results):
    # girdle's band KKT solver (the default here) and MUMPS reach the same optimum.
    m = girdle.solve(model, linear_solver="mumps")
    assert m.summary["linear_solver"] == ["mumps"]
    assert np.max(np.abs(m.activations - default_results.activations)) < 1e-8
    assert np.max(np.abs(m.reactions_N - default_results.reactions_N)) < 1e-6
    with pytest.raises(ValueError, match="use auto, schur or mumps"):
        girdle.solve(model, linear_solver="no-such-solver")

# ISB joint angles in Python: Motion.isb_angles and girdle.isb_angles(), beside Motion.angles
# (DSEM), for a generated motion and one read back from a file written by the CLI.
import subprocess

import numpy as np
import pytest

import girdle


def test_names():
    assert girdle.ISB_ANGLE_NAMES[:3] == ("isb_sc_y", "isb_sc_x", "isb_sc_z")
    assert girdle.ISB_ANGLE_NAMES[9:12] == ("isb_ht_y1", "isb_ht_x", "isb_ht_y2")
    assert len(girdle.ISB_ANGLE_NAMES) == 15 and len(set(girdle.ISB_ANGLE_NAMES)) == 15
    assert len(girdle.ANGLE_NAMES) == 11 and girdle.ANGLE_NAMES[7] == "humerus_elevation"


def test_abduction_has_isb_angles(model):
    m = girdle.abduction(model, start_deg=20, end_deg=90, duration_s=1.0, rate_hz=10)
    assert m.angles.shape == (11, 11)  # frames × DSEM angles
    assert m.isb_angles.shape == (11, 15) and m.isb_angle_names == list(girdle.ISB_ANGLE_NAMES)
    np.testing.assert_array_equal(m.isb_angles, girdle.isb_angles(model, m))
    col = girdle.ISB_ANGLE_NAMES.index
    # HT elevation is minus the DSEM humeral elevation (the arm along the humerus's y axis).
    np.testing.assert_allclose(m.isb_angles[:, col("isb_ht_x")], -m.angles[:, girdle.ANGLE_NAMES.index("humerus_elevation")],
                               atol=1e-3)
    # The scapula rotates upward (ISB x negative and falling) as the arm rises.
    st_x = m.isb_angles[:, col("isb_st_x")]
    assert st_x[-1] < st_x[0] - np.radians(10)


def test_read_motion_recomputes_them(model, cli, tmp_path):
    path = tmp_path / "abd.sto"
    subprocess.run([cli, "motion", "abduction", "--end-deg", "60", "--duration", "1", "--rate", "10", "--out", str(path)],
                   check=True, capture_output=True)
    m = girdle.read_motion(str(path), model)
    assert m.isb_angles.shape == (m.frames, 15)
    # The file's columns hold the same numbers (rad) as the Python module computes.
    lines = path.read_text().splitlines()
    start = lines.index("endheader") + 1
    labels = lines[start].split("\t")
    data = np.array([[float(x) for x in line.split("\t")] for line in lines[start + 1:]])
    for j, name in enumerate(girdle.ISB_ANGLE_NAMES):
        np.testing.assert_array_equal(data[:, labels.index(name)], m.isb_angles[:, j], err_msg=name)


def test_aa_frame_needs_the_landmark(model, tmp_path, source_dir):
    # The built-in model carries an (estimated) AA; the same model without it cannot give the
    # ISB scapula frame.
    text = (source_dir / "models" / "quental2012.yaml").read_text().splitlines(keepends=True)
    no_aa = tmp_path / "no_aa.yaml"
    no_aa.write_text("".join(t for t in text if not t.startswith("      AA: [")))
    bare = girdle.load_model(str(no_aa))
    m = girdle.abduction(bare, start_deg=20, end_deg=30, duration_s=0.2, rate_hz=10)
    with pytest.raises(girdle.MotionError, match="Scapula/AA"):
        girdle.isb_angles(bare, m, scapula_frame="AA")
    assert girdle.isb_angles(model, m, scapula_frame="AA").shape == (len(m.time), 15)
    with pytest.raises(girdle.MotionError, match="'AC'"):
        girdle.isb_angles(model, m, scapula_frame="XY")


def test_rhythm_choice_follows_bone_pins_or_the_regression(model):
    # The bone-pin rhythm (default) puts the scapula's ISB internal rotation near Ludewig et al.'s
    # coronal-plane mean at 90 deg (30.8 deg); the regression, on the paper's more protracted rest
    # girdle, leaves it far above (docs/motions.md section 2).
    col = girdle.ISB_ANGLE_NAMES.index
    for rhythm, lo, hi in (("ludewig2009", 26.0, 36.0), ("degroot2001", 40.0, 70.0)):
        m = girdle.abduction(model, start_deg=89.5, end_deg=90.5, duration_s=0.1, rate_hz=10, rhythm=rhythm)
        st_y = np.degrees(m.isb_angles[:, col("isb_st_y")])
        assert lo < st_y.mean() < hi, (rhythm, st_y)
    with pytest.raises(girdle.MotionError, match="unknown shoulder rhythm"):
        girdle.abduction(model, rhythm="inman")

#!/usr/bin/env python3
"""validation/osim_forward_kinematics.py follows OpenSim's kinematic conventions (issue 20).

1. OpenSim's own answer: the thoracoscapular IK solutions (tests/data/thoracoscapular/, made by
   OpenSim's IK on the subject models) were solved with the model's PointConstraint AC enforced
   (constraint_weight Infinity, accuracy 1e-5, the IK setup's defaults). So with OpenSim's
   conventions the constraint's clavicle point and scapula point coincide at every frame to IK's
   assembly accuracy. Checked on ABD01, FLX01, SHRUG01 (noWeight model, every 5th row) and
   SHRUG21 (2 kg model, every row; tests/data/motion/): largest gap <= 1e-5 m. Then each
   convention of the ScapulothoracicJoint and the CustomJoint is turned wrong in turn (radii not
   swapped, no pi/2 turn of the ellipsoid frame, no turn back of the mobilizer frame, CustomJoint
   axes fixed instead of moving): the median gap must grow above 1 mm, 100 times the largest
   gap of the right conventions.
2. Analytic cases on a small model written here: CustomJoint moving axes, translations in the
   parent's axes, a SimmSpline coupling, PinJoint, WeldJoint, the ScapulothoracicJoint at poses
   whose ellipsoid point is known, a locked coordinate, and the degree rules of .mot files.
3. SIMM's spline: interpolates its knots, reproduces a cubic exactly (its end conditions take the
   third derivative from the end points), is the parabola through three points and the line
   through two, and continues linearly with the end slopes.
4. The command line writes OpenSim's _ik_model_marker_locations.sto layout, equal to the API's
   positions; errors name the file and line.
5. With GIRDLE given, girdle's own import (io/osim_reader) against this evaluator: every marker
   at every frame of the four trials to 1e-6 m (`girdle motion check --marker-locations`), and
   `girdle model check` of both subject models (7 bodies, 17 coordinates, 14 DOF, joints closed
   to 1e-9 m at the assembled default pose). Then the user's path: the evaluator's marker table read by `girdle subject fit`
   (SHRUG01) and `girdle motion markers` (ABD01, FLX01 on that subject) under the TSM-to-ISB
   marker map: every frame assembled, the elbow held straight, median marker RMS below 10 mm.

Usage: python3 tests/thoracoscapular/run_forward_kinematics.py ROOT [GIRDLE]   (needs numpy)
"""
import dataclasses
import math
import pathlib
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError:
    sys.exit(f"{sys.executable}: numpy is not installed (Debian: python3-numpy; run with /usr/bin/python3)")

ROOT = pathlib.Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2]
GIRDLE = sys.argv[2] if len(sys.argv) > 2 else None
sys.path.insert(0, str(ROOT / "validation"))
import osim_forward_kinematics as fk  # noqa: E402

DATA = ROOT / "tests" / "data" / "thoracoscapular"
FAILURES = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        FAILURES.append(what)


# ----------------------------------------------------------------------------- 1. AC gap

TRIALS = [("ABD01_20Hz.mot", "TSM_subject_noWeight.osim"), ("FLX01_20Hz.mot", "TSM_subject_noWeight.osim"),
          ("SHRUG01_20Hz.mot", "TSM_subject_noWeight.osim"),
          ("../motion/SHRUG21.mot", "TSM_subject_2kgWeight.osim")]
WRONG = ["ellipsoid_radii_swapped", "ellipsoid_frame_quarter_turn", "mobilizer_quarter_turn", "custom_axes_moving"]


def ac_gaps(model, motion, conv):
    return np.array([model.constraint_gaps(motion.frame(k), conv)["AC"] for k in range(len(motion.time))])


def check_ac_gap():
    for trial, model_file in TRIALS:
        model = fk.Model(DATA / model_file)
        motion = fk.MotionTable(DATA / trial, model)
        name = pathlib.Path(trial).stem
        check(motion.in_degrees and not motion.missing, f"{name}: in degrees, every coordinate has a column")
        right = ac_gaps(model, motion, fk.Conventions())
        check(right.max() <= 1e-5, f"{name} ({len(right)} frames): AC gap with OpenSim's conventions: median "
                                   f"{np.median(right):.2e} m, max {right.max():.2e} m (<= 1e-5 m)")
        for flag in WRONG:
            wrong = ac_gaps(model, motion, dataclasses.replace(fk.Conventions(), **{flag: False}))
            check(np.median(wrong) > max(1e-3, 100 * right.max()),
                  f"{name}: {flag} turned wrong: AC gap median {np.median(wrong) * 1e3:.2f} mm, "
                  f"max {wrong.max() * 1e3:.2f} mm (> 1 mm and > 100 x the right max)")


# ----------------------------------------------------------------------------- 2. analytic model

SMALL_MODEL = """<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
 <Model name="small">
  <Ground name="ground"/>
  <BodySet name="bodyset"><objects>
   <Body name="a"><mass>1</mass></Body>
   <Body name="b"><mass>1</mass>
    <components><PhysicalOffsetFrame name="b_extra"><socket_parent>..</socket_parent>
     <translation>0 0 1</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame></components></Body>
   <Body name="c"><mass>1</mass></Body>
   <Body name="d"><mass>1</mass></Body>
   <Body name="s"><mass>1</mass></Body>
  </objects></BodySet>
  <JointSet name="jointset"><objects>
   <CustomJoint name="ja">
    <socket_parent_frame>ground_offset</socket_parent_frame><socket_child_frame>a_offset</socket_child_frame>
    <coordinates>
     <Coordinate name="rz"><default_value>0</default_value></Coordinate>
     <Coordinate name="rx"><default_value>0</default_value></Coordinate>
     <Coordinate name="tx"><default_value>0</default_value></Coordinate>
    </coordinates>
    <frames>
     <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
      <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
     <PhysicalOffsetFrame name="a_offset"><socket_parent>/bodyset/a</socket_parent>
      <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
    </frames>
    <SpatialTransform>
     <TransformAxis name="rotation1"><coordinates>rz</coordinates><axis>0 0 1</axis>
      <LinearFunction name="function"><coefficients> 1 0</coefficients></LinearFunction></TransformAxis>
     <TransformAxis name="rotation2"><coordinates>rx</coordinates><axis>1 0 0</axis>
      <LinearFunction name="function"><coefficients> 1 0</coefficients></LinearFunction></TransformAxis>
     <TransformAxis name="rotation3"><coordinates></coordinates><axis>0 1 0</axis>
      <Constant name="function"><value>0</value></Constant></TransformAxis>
     <TransformAxis name="translation1"><coordinates>tx</coordinates><axis>1 0 0</axis>
      <LinearFunction name="function"><coefficients> 1 0</coefficients></LinearFunction></TransformAxis>
     <TransformAxis name="translation2"><coordinates>rz</coordinates><axis>0 1 0</axis>
      <MultiplierFunction name="function"><function><SimmSpline><x> 0 1 2 3</x><y> 0 1 8 27</y></SimmSpline></function>
       <scale>0.5</scale></MultiplierFunction></TransformAxis>
     <TransformAxis name="translation3"><coordinates></coordinates><axis>0 0 1</axis>
      <MultiplierFunction name="function"><function><Constant><value>0</value></Constant></function>
       <scale>2</scale></MultiplierFunction></TransformAxis>
    </SpatialTransform>
   </CustomJoint>
   <PinJoint name="jb">
    <socket_parent_frame>a_offset</socket_parent_frame><socket_child_frame>b_offset</socket_child_frame>
    <coordinates><Coordinate name="pin"><default_value>0</default_value></Coordinate></coordinates>
    <frames>
     <PhysicalOffsetFrame name="a_offset"><socket_parent>/bodyset/a</socket_parent>
      <translation>1 0 0</translation><orientation>1.5707963267948966 0 0</orientation></PhysicalOffsetFrame>
     <PhysicalOffsetFrame name="b_offset"><socket_parent>/bodyset/b</socket_parent>
      <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
    </frames>
   </PinJoint>
   <WeldJoint name="jc">
    <socket_parent_frame>b_offset</socket_parent_frame><socket_child_frame>c_offset</socket_child_frame>
    <frames>
     <PhysicalOffsetFrame name="b_offset"><socket_parent>/bodyset/b</socket_parent>
      <translation>0 2 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
     <PhysicalOffsetFrame name="c_offset"><socket_parent>/bodyset/c</socket_parent>
      <translation>0 1 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
    </frames>
   </WeldJoint>
   <CustomJoint name="jd">
    <socket_parent_frame>ground_offset</socket_parent_frame><socket_child_frame>d_offset</socket_child_frame>
    <coordinates><Coordinate name="locked_q"><default_value>0.25</default_value><locked>true</locked></Coordinate></coordinates>
    <frames>
     <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
      <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
     <PhysicalOffsetFrame name="d_offset"><socket_parent>/bodyset/d</socket_parent>
      <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
    </frames>
    <SpatialTransform>
     <TransformAxis name="rotation1"><coordinates></coordinates><axis>1 0 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
     <TransformAxis name="rotation2"><coordinates></coordinates><axis>0 1 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
     <TransformAxis name="rotation3"><coordinates></coordinates><axis>0 0 1</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
     <TransformAxis name="translation1"><coordinates>locked_q</coordinates><axis>1 0 0</axis>
      <LinearFunction name="function"><coefficients> 1 0</coefficients></LinearFunction></TransformAxis>
     <TransformAxis name="translation2"><coordinates></coordinates><axis>0 1 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
     <TransformAxis name="translation3"><coordinates></coordinates><axis>0 0 1</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
    </SpatialTransform>
   </CustomJoint>
   <ScapulothoracicJoint name="st">
    <socket_parent_frame>ground_offset</socket_parent_frame><socket_child_frame>s_offset</socket_child_frame>
    <coordinates>
     <Coordinate name="q1"><default_value>0</default_value></Coordinate>
     <Coordinate name="q2"><default_value>0</default_value></Coordinate>
     <Coordinate name="q3"><default_value>0</default_value></Coordinate>
     <Coordinate name="q4"><default_value>0</default_value></Coordinate>
    </coordinates>
    <frames>
     <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
      <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
     <PhysicalOffsetFrame name="s_offset"><socket_parent>/bodyset/s</socket_parent>
      <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
    </frames>
    <thoracic_ellipsoid_radii_x_y_z>0.1 0.2 0.3</thoracic_ellipsoid_radii_x_y_z>
    <scapula_winging_axis_origin>0.01 0.02</scapula_winging_axis_origin>
    <scapula_winging_axis_direction>0</scapula_winging_axis_direction>
   </ScapulothoracicJoint>
  </objects></JointSet>
  <MarkerSet name="markerset"><objects>
   <Marker name="a_o"><socket_parent_frame>/bodyset/a</socket_parent_frame><location>0 0 0</location></Marker>
   <Marker name="a_x"><socket_parent_frame>/bodyset/a</socket_parent_frame><location>1 0 0</location></Marker>
   <Marker name="a_y"><socket_parent_frame>/bodyset/a</socket_parent_frame><location>0 1 0</location></Marker>
   <Marker name="b_z"><socket_parent_frame>/bodyset/b/b_extra</socket_parent_frame><location>0 0 0</location></Marker>
   <Marker name="b_x"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>1 0 0</location></Marker>
   <Marker name="c_o"><socket_parent_frame>/bodyset/c</socket_parent_frame><location>0 0 0</location></Marker>
   <Marker name="d_o"><socket_parent_frame>/bodyset/d</socket_parent_frame><location>0 0 0</location></Marker>
   <Marker name="s_o"><socket_parent_frame>/bodyset/s</socket_parent_frame><location>0 0 0</location></Marker>
   <Marker name="s_x"><socket_parent_frame>/bodyset/s</socket_parent_frame><location>1 0 0</location></Marker>
  </objects></MarkerSet>
 </Model>
</OpenSimDocument>
"""


def close(a, b, tol=1e-12):
    return np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=tol, rtol=0)


def check_small_model(tmp):
    path = tmp / "small.osim"
    path.write_text(SMALL_MODEL)
    m = fk.Model(path)
    names = [mk[0] for mk in m.markers]
    types = {n: c.motion_type for n, c in m.coordinates.items()}
    check(types == {"rz": "Coupled", "rx": "Rotational", "tx": "Translational", "pin": "Rotational",
                    "locked_q": "Translational", "q1": "Rotational", "q2": "Rotational", "q3": "Rotational",
                    "q4": "Rotational"},
          f"motion types by OpenSim's rule (rz also drives a spline translation: Coupled): {types}")

    def at(**q):
        full = m.default_q()
        full.update(q)
        return dict(zip(names, m.marker_positions(full)))

    h = math.pi / 2
    p = at(rz=h, rx=h)
    ax, ay = p["a_x"] - p["a_o"], p["a_y"] - p["a_o"]
    # Moving axes: Rz(90) then Rx(90) about the turned x (ground y): a's x -> ground y, a's y -> ground z.
    # (Fixed axes, Rx then Rz about ground's axes, would put a's x on ground z.)
    check(close(ax, [0, 1, 0]) and close(ay, [0, 0, 1]),
          f"CustomJoint: rotation2's axis turns with rotation1 (a's x {ax.round(12)}, y {ay.round(12)})")
    # Translations along the parent's axes, unrotated; translation2 = 0.5 * SimmSpline(rz) of x^3.
    d = at(rz=1.0, tx=0.3)["a_o"] - at(rz=1.0, tx=0.0)["a_o"]
    check(close(d, [0.3, 0, 0]), f"CustomJoint: translation1 along the parent's x, not a's, at rz = 1 ({d.round(12)})")
    for rz in (0.5, 1.7, 2.5, 3.5, -0.5):
        o = at(rz=rz)["a_o"]
        want = 0.5 * (rz ** 3 if 0 <= rz <= 3 else (27 + 27 * (rz - 3) if rz > 3 else 0.0 * rz))
        check(close(o, [0, want, 0], 1e-12),
              f"MultiplierFunction(SimmSpline through x^3 at 0..3) x 0.5 at rz = {rz}: {o[1]:.15g} (want {want:.15g}; "
              "beyond the knots linear with the end slope)")
    # PinJoint about the common z of its frames; a_offset is 1 m along a's x and turned 90 deg about x.
    p = at(pin=h)
    check(close(p["b_x"], [1, 0, 1]), f"PinJoint: b's x after 90 deg about the offset frame's z: {p['b_x'].round(12)}")
    check(close(p["b_z"], [1, -1, 0]), f"a body's PhysicalOffsetFrame (socket_parent '..'): {p['b_z'].round(12)}")
    check(close(at()["c_o"], [1, 0, 1]), f"WeldJoint: c's origin at b_offset less c_offset: {at()['c_o'].round(12)}")
    # ScapulothoracicJoint, radii (rX, rY, rZ) = (0.1, 0.2, 0.3): with the pi/2 turn and the radii
    # swap together, the ellipsoid's semi-axes along P's x, y, z are rX, rY, rZ (the property's name).
    for q, want, what in (({}, [0, 0, 0.3], "q = 0: on P's +z at rZ"),
                          ({"q2": h}, [0, 0.2, 0], "elevation 90 deg: on P's +y at rY"),
                          ({"q1": -h}, [-0.1, 0, 0], "abduction -90 deg: on P's -x at rX")):
        s = at(**q)["s_o"]
        check(close(s, want), f"ScapulothoracicJoint, {what}: {s.round(12)}")
    s = at(q3=0.4)
    check(close(s["s_x"] - s["s_o"], [math.cos(0.4), math.sin(0.4), 0]),
          "ScapulothoracicJoint: upward rotation at the pole spins the scapula about the normal (P's z)")
    s = at(q4=h)
    check(close(s["s_o"], [0.01, 0, 0.31]) and close(s["s_x"] - s["s_o"], [0, 0, -1]),
          f"ScapulothoracicJoint: winging 90 deg about B1's y through (0.01, 0.02, 0): {s['s_o'].round(12)}")

    # Degree rules: a legacy .mot (no version line) is in degrees whatever inDegrees says; only
    # Rotational columns are converted (tx metres, rz Coupled); a locked coordinate keeps its
    # default; a missing column keeps the default, with a note.
    header = "name\nnRows=2\nnColumns=6\ninDegrees=no\nendheader\n"
    body = "time\trz\trx\ttx\tlocked_q\tpin\n0\t0.5\t90\t0.3\t0.9\t-90\n0.01\t0.5\t45\t0.3\t0.9\t0\n"
    (tmp / "legacy.mot").write_text(header + body)
    t = fk.MotionTable(tmp / "legacy.mot", m)
    f0 = t.frame(0)
    check(t.in_degrees and close([f0["rz"], f0["rx"], f0["tx"], f0["locked_q"], f0["pin"]], [0.5, h, 0.3, 0.25, -h]),
          f"legacy .mot: degrees; Rotational columns converted, Coupled and Translational not; locked kept: {f0}")
    check("q1" in t.missing and any("locked" in n for n in t.notes) and any("'q1'" in n for n in t.notes),
          f"missing and locked coordinates are noted: {t.notes}")
    (tmp / "v1.sto").write_text(header.replace("name\n", "name\nversion=1\n") + body)
    t = fk.MotionTable(tmp / "v1.sto", m)
    check(not t.in_degrees and close(t.frame(0)["rx"], 90.0), "version=1 .sto with inDegrees=no: radians as written")
    (tmp / "v1d.mot").write_text(header.replace("name\n", "name\nversion=1\n").replace("=no", "=yes") + body)
    check(close(fk.MotionTable(tmp / "v1d.mot", m).frame(1)["rx"], h / 2), "version=1 .mot with inDegrees=yes: degrees")

    # The command line: OpenSim's _ik_model_marker_locations.sto layout, the API's numbers.
    out = tmp / "markers.sto"
    p = subprocess.run([sys.executable, str(ROOT / "validation" / "osim_forward_kinematics.py"), str(path),
                        str(tmp / "legacy.mot"), "--out", str(out), "--frames", "1:2"], capture_output=True, text=True)
    lines = out.read_text().splitlines() if out.exists() else []
    ok = p.returncode == 0 and lines[1:6] == ["version=1", "nRows=1", f"nColumns={1 + 3 * len(names)}",
                                              "inDegrees=no", "endheader"]
    labels = lines[6].split("\t") if ok else []
    ok = ok and labels == ["time"] + [f"{n}_{a}" for n in names for a in ("tx", "ty", "tz")]
    if ok:
        row = [float(x) for x in lines[7].split("\t")]
        q = fk.MotionTable(tmp / "legacy.mot", m).frame(1)
        ok = row[0] == 0.01 and close(row[1:], m.marker_positions(q).ravel(), 1e-11) and len(lines) == 8
    check(ok, f"CLI: header, labels NAME_tx/_ty/_tz, frame 1 only, values as the API ({p.returncode}: {p.stderr.strip()})")
    bad = SMALL_MODEL.replace('<PinJoint name="jb">', '<BallJoint name="jb">').replace("</PinJoint>", "</BallJoint>")
    (tmp / "bad.osim").write_text(bad)
    line = bad[:bad.index("<BallJoint")].count("\n") + 1
    p = subprocess.run([sys.executable, str(ROOT / "validation" / "osim_forward_kinematics.py"), str(tmp / "bad.osim"),
                        str(tmp / "legacy.mot"), "--out", str(tmp / "bad.sto")], capture_output=True, text=True)
    check(p.returncode == 1 and f"bad.osim line {line}, BallJoint jb" in p.stderr and not (tmp / "bad.sto").exists(),
          f"an unknown joint type: exit 1, file and line named, no output: {p.stderr.strip()}")


# ----------------------------------------------------------------------------- 3. SIMM spline


def check_simm_spline():
    rng = np.random.default_rng(20)
    x = np.cumsum(rng.uniform(0.1, 1.0, 9))
    cubic = lambda t: 2 * t ** 3 - t ** 2 + 3 * t - 1  # noqa: E731
    dcubic = lambda t: 6 * t ** 2 - 2 * t + 3  # noqa: E731
    s = fk.SimmSpline(x, cubic(x))
    check(close([s(v) for v in x], cubic(x), 1e-9), "SimmSpline interpolates its knots")
    tt = np.linspace(x[0], x[-1], 301)
    err = max(abs(s(v) - cubic(v)) for v in tt)
    check(err < 1e-9 * abs(cubic(x[-1])), f"SimmSpline reproduces a cubic between non-uniform knots (max error {err:.1e})")
    ends = [s(x[0] - 0.5), s(x[-1] + 0.5)]
    check(close(ends, [cubic(x[0]) - 0.5 * dcubic(x[0]), cubic(x[-1]) + 0.5 * dcubic(x[-1])], 1e-8),
          "SimmSpline beyond its knots: linear with the end slopes")
    p = fk.SimmSpline([0.0, 1.0, 3.0], [0.0, -1.0, 3.0])  # x^2 - 2x
    check(close([p(0.5), p(2.0), p(2.5)], [-0.75, 0.0, 1.25]), "three knots: the parabola through them")
    line = fk.SimmSpline([1.0, 3.0], [2.0, 6.0])
    check(close([line(2.0), line(0.0), line(4.0)], [4.0, 0.0, 8.0]), "two knots: the line through them")
    nat = fk.SimmSpline([0.0, 1.0, 2.0, 3.0, 4.0], [0.0, 1.0, 0.0, 1.0, 0.0])
    # Not the natural spline: its end second derivatives are not zero for this zig-zag.
    check(abs(2 * nat.c[0]) > 1.0, f"end conditions are not the natural spline's (s''(x0) = {2 * nat.c[0]:.3f})")


# ----------------------------------------------------------------------------- 5. into girdle

MAP = "ij=IJ,px=PX,c7=C7,t8=T8,sc=SC,ac=AC,aa=AA,ts=TS,ai=AI,HumHead_Center=GH,EpL=EL,EpM=EM"


def check_girdle(tmp):
    def fk_table(trial):
        out = tmp / f"{pathlib.Path(trial).stem}.sto"
        subprocess.run([sys.executable, str(ROOT / "validation" / "osim_forward_kinematics.py"),
                        str(DATA / "TSM_subject_noWeight.osim"), str(DATA / trial), "--out", str(out)], check=True,
                       capture_output=True)
        return out

    def girdle(*args):
        return subprocess.run([GIRDLE, *map(str, args)], capture_output=True, text=True)

    p = girdle("subject", "fit", fk_table("SHRUG01_20Hz.mot"), "--body-mass-kg", 52, "--marker-map", MAP,
               "--gh-max-shift-mm", 25, "--elbow-deg", 0, "--out", tmp / "subject.yaml")
    check(p.returncode == 0 and (tmp / "subject.yaml").exists(),
          f"girdle subject fit reads the evaluator's .sto ({p.returncode}: {p.stderr.strip()[:300]})")
    for trial in ("ABD01_20Hz.mot", "FLX01_20Hz.mot"):
        table = fk_table(trial)
        frames = len(fk.MotionTable(DATA / trial, fk.Model(DATA / "TSM_subject_noWeight.osim")).time)
        p = girdle("motion", "markers", table, "--model", tmp / "subject.yaml", "--marker-map", MAP, "--elbow-deg", 0,
                   "--out", tmp / "m.sto", "--residuals", tmp / "r.csv")
        status = next((ln.split() for ln in p.stdout.splitlines() if ln.strip().startswith("status")), [])
        ok = p.returncode == 0 and status[1:3] == ["ok", str(frames)]
        rms = [float(x.split(",")[2]) for x in (tmp / "r.csv").read_text().splitlines()[1:]] if ok else [math.inf]
        held = "the elbow flexion is held at 0 deg" in p.stdout
        check(ok and held and float(np.median(rms)) < 10.0,
              f"girdle motion markers {trial}: {' '.join(status)} of {frames} frames, elbow held {held}, median marker "
              f"RMS {np.median(rms):.2f} mm (< 10) ({p.returncode}: {p.stderr.strip()[:300]})")


def read_sto(path):
    lines = pathlib.Path(path).read_text().splitlines()
    start = lines.index("endheader") + 1
    labels = lines[start].split("\t")
    return labels, np.array([[float(v) for v in ln.split("\t")] for ln in lines[start + 1:] if ln.strip()])


def check_girdle_import(tmp):
    """girdle's own import of the models (io/osim_reader) against this evaluator: every marker
    at every frame of the four trials to 1e-6 m, and the counts `model check` prints."""
    for trial, model in TRIALS:
        ours = tmp / "fk.sto"
        theirs = tmp / "girdle.sto"
        subprocess.run([sys.executable, str(ROOT / "validation" / "osim_forward_kinematics.py"), str(DATA / model),
                        str(DATA / trial), "--out", str(ours)], check=True, capture_output=True)
        p = subprocess.run([GIRDLE, "motion", "check", DATA / trial, "--model", DATA / model, "--marker-locations",
                            theirs], capture_output=True, text=True)
        if p.returncode != 0:
            check(False, f"girdle motion check {trial} --marker-locations ({p.stderr.strip()[:300]})")
            continue
        la, a = read_sto(ours)
        lb, b = read_sto(theirs)
        same_labels = la == lb and a.shape == b.shape
        worst = float(np.abs(a[:, 1:] - b[:, 1:]).max()) if same_labels else math.inf
        check(same_labels and worst <= 1e-6,
              f"girdle's import = the evaluator on {trial}: {len(la) // 3} markers x {a.shape[0]} frames, largest "
              f"difference {worst:.2e} m (<= 1e-6)")
    for model, dof in (("TSM_subject_noWeight.osim", 14), ("TSM_subject_2kgWeight.osim", 14)):
        p = subprocess.run([GIRDLE, "model", "check", DATA / model, "--json"], capture_output=True, text=True)
        if p.returncode != 0:
            check(False, f"girdle model check {model} ({p.stderr.strip()[:300]})")
            continue
        import json
        j = json.loads(p.stdout)
        kinds = {g["name"]: g["kind"] for g in j["joints"]}
        check(j["bodies"] == 7 and len(j["joint_coordinates"]) == 17 and j["dof"] == dof and
              j["reference_residual_m"] <= 1e-9 and kinds.get("scapulothoracic") == "scapulothoracic" and
              kinds.get("AC") == "spherical" and kinds.get("sternoclavicular") == "universal",
              f"girdle model check {model}: {j['bodies']} bodies, {len(j['joint_coordinates'])} coordinates, "
              f"{j['dof']} DOF (17 - 3 of AC), joints assembled to {j['reference_residual_m']:.1e} m (<= 1e-9)")


def main():
    check_ac_gap()
    with tempfile.TemporaryDirectory(prefix="girdle-fk-") as d:
        check_small_model(pathlib.Path(d))
        if GIRDLE:
            check_girdle_import(pathlib.Path(d))
            check_girdle(pathlib.Path(d))
    check_simm_spline()
    if FAILURES:
        print(f"\n{len(FAILURES)} check(s) failed")
        return 1
    print("\nall checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

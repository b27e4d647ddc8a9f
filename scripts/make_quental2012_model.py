#!/usr/bin/env python3
"""Generate models/quental2012.yaml, the Quental et al. (2012) upper-limb model (skeleton and muscles).

Inputs (copies of the paper's tables, see models/quental2012/source/README.md):
    models/quental2012/source/bodies.csv     Tables 1, 2, 3: mass, principal inertia, COM, axes
    models/quental2012/source/landmarks.csv  Table 6: bony landmarks in the body frames
    models/quental2012/source/muscle_paths.csv               Table 5: the 37 muscle paths
    models/quental2012/source/muscle_parameter_sources.csv   F0, source L0/LTs/pennation per segment
    models/quental2012/source/reference_path_lengths.csv     written by the C++ path engine
        (girdle model reference-lengths): each path's length at the reference pose and its
        range over the default abduction; see the muscle part below and the model README

Output: models/quental2012.yaml (girdle model format, docs/model-format.md), with a comment
on every number saying which table it comes from. The only derived numbers are the
semi-axes of the rib-cage ellipsoid (see ellipsoid_semi_axes below and
models/quental2012/README.md); the joint gaps quoted in comments are computed here too.

Usage:
    python3 scripts/make_quental2012_model.py            # (re)write the model file
    python3 scripts/make_quental2012_model.py --check    # exit 1 if the file is out of date
    python3 scripts/make_quental2012_model.py --stdout   # print instead of writing
    python3 scripts/make_quental2012_model.py --bootstrap  # provisional parameters (new paths)
    python3 scripts/make_quental2012_model.py --report   # the parameter table (Markdown)

Standard-library Python 3 only.
"""

import argparse
import csv
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE_DIR = ROOT / "models" / "quental2012" / "source"
class Configuration:
    """One model file the script writes. `bonepin` (quental2012, the default model): the rib-cage
    ellipsoid fitted to bone-pin scapula poses, the reference scapula seated on it, the thorax
    cylinders under the scapula cleared, and the conoid ligament as a force element. `paper`
    (quental2012-paper): the paper's form as printed: the derived ellipsoid centred at the rib-cage
    COM, the Table 3 pose, the Table 5 radii, no ligament (7 bodies, 49 coordinates, 40
    constraints, 9 degrees of freedom)."""

    def __init__(self, name, bonepin):
        self.name = name
        self.bonepin = bonepin
        self.output = ROOT / "models" / f"{name}.yaml"
        suffix = "" if bonepin else "_paper"
        self.lengths_csv = SOURCE_DIR / f"reference_path_lengths{suffix}.csv"
        self.lengths_command = (f"build/girdle model reference-lengths models/{name}.yaml "
                                f"--out models/quental2012/source/{self.lengths_csv.name}")


CONFIGURATIONS = {"bonepin": Configuration("quental2012", True), "paper": Configuration("quental2012-paper", False)}
SCRIPT = "scripts/make_quental2012_model.py"

# The paper's body names; girdle names have no spaces.
BODY_NAMES = {
    "Thorax": "Thorax",
    "Rib cage": "RibCage",
    "Clavicle": "Clavicle",
    "Scapula": "Scapula",
    "Humerus": "Humerus",
    "Ulna": "Ulna",
    "Radius": "Radius",
}

# Joints of the paper (section 2): (name, type, parent, child, parent landmarks, child landmarks).
# For a revolute joint the landmarks are (joint centre, second point on the hinge axis).
JOINTS = [
    ("SC", "spherical", "Thorax", "Clavicle", ("SC",), ("SC",), "sternoclavicular"),
    ("AC", "spherical", "Clavicle", "Scapula", ("AC",), ("AC",), "acromioclavicular"),
    ("GH", "spherical", "Scapula", "Humerus", ("GH",), ("GH",), "glenohumeral"),
    ("HU", "revolute", "Humerus", "Ulna", ("HUC", "PHUC"), ("EJC", "PEJC"), "humeroulnar"),
    ("RU", "revolute", "Ulna", "Radius", ("RUC", "PRUC"), ("RUC", "PRUC"), "radioulnar"),
]

# The conoid ligament (not in the paper's equations of motion; models/quental2012/README.md
# section 9): a taut, tension-only force element of free length (`length: free`): its tension
# holds the clavicle's spin in the dynamics, while its length follows the motion (bone-pin
# girdle motion changes it by 4-6 mm, which a rigid link of constant length would forbid).
# ESTIMATED attachments, since the paper's ligament data ([47]) are not printed:
#   CT, conoid tubercle: on the clavicle's postero-inferior surface 45 mm medial to AC
#     (the tubercle's centre lies 45-47 mm from the lateral end in anatomical series),
#     10 mm posterior of and 8 mm below the COM like the subclavius insertion (inferior surface);
#   CB, coracoid base: the scapula point CONOID_LENGTH_M straight below CT at the reference
#     pose (the ligament hangs nearly vertically; it is 12 mm from the pectoralis minor
#     insertion on the medial coracoid, where the base is).
CONOID_TUBERCLE = [-0.010, -0.008, 0.036]  # Clavicle frame: AC z = 0.0809 - 0.045
CONOID_LENGTH_M = 0.020
LIGAMENTS = [("CONOID", "Clavicle", "Scapula", "CT", "CB", "conoid ligament (coracoclavicular)")]
ESTIMATED_LANDMARKS = {
    ("Clavicle", "CT"): "conoid tubercle, conoid ligament origin (ESTIMATE, see LIGAMENTS)",
    ("Scapula", "CB"): "coracoid base, conoid ligament insertion (ESTIMATE, see LIGAMENTS)",
}


def add_ligament_landmarks(bodies):
    clavicle, scapula = bodies["Clavicle"], bodies["Scapula"]
    clavicle.landmarks.append(("CT", [f"{v:.6f}" for v in CONOID_TUBERCLE], "estimate"))
    below = sub(clavicle.to_global(CONOID_TUBERCLE), [0.0, CONOID_LENGTH_M, 0.0])
    scapula.landmarks.append(("CB", [f"{v:.6f}" for v in scapula.to_local(below)], "estimate"))


# ISB landmarks a lab records that Table 6 does not print (ESTIMATES, both configurations), so
# that measured landmark files fit without renaming. Taken from the thoracoscapular model's
# markers (Seth et al. 2019, TSM_subject_noWeight.osim, ../shared/peers/thoracoscapular):
#   PX, C7, T8: expressed in the ISB thorax frame the TSM's own IJ, PX, C7, T8 define (our
#     thorax frame is that frame), unscaled (the paper gives no thorax dimension);
#   AA: expressed in a frame of AC, TS, AI (origin AC, z = AC - TS, x normal to the plane)
#     and scaled by our |AC - TS| over the TSM's;
#   EL, EM: on the HU hinge axis through HUC, each half the TSM's epicondylar width (69.8 mm)
#     from it, EL lateral (the axis points laterally).
# `girdle subject fit` replaces them with the subject's own positions.
TSM_THORAX = {"IJ": [0.0047623927, -0.0033277471, 0.0009181394], "C7": [-0.0954116425, 0.0334291880, 0.0],
              "T8": [-0.1179618490, -0.1576015668, 0.0], "PX": [0.0740354085, -0.1676837806, 0.0]}
TSM_SCAPULA = {"AC": [-0.0103945633, -0.0018956773, -0.0168493737], "TS": [-0.0720458175, -0.0020277049, -0.0858618457],
               "AI": [-0.1005859968, -0.1122220203, -0.0869440923], "AA": [-0.0229313064, 0.0067439047, 0.0220190056]}
TSM_EPICONDYLES = {"EL": [0.00163709, -0.242174, 0.022923], "EM": [0.0018038472, -0.2391128248, -0.0460040241]}
ISB_ESTIMATES = {
    ("Thorax", "PX"): "processus xiphoideus (ESTIMATE from the thoracoscapular model)",
    ("Thorax", "C7"): "processus spinosus of C7 (ESTIMATE from the thoracoscapular model)",
    ("Thorax", "T8"): "processus spinosus of T8 (ESTIMATE from the thoracoscapular model)",
    ("Scapula", "AA"): "angulus acromialis (ESTIMATE from the thoracoscapular model)",
    ("Humerus", "EL"): "lateral epicondyle (ESTIMATE: on the HU axis, thoracoscapular width)",
    ("Humerus", "EM"): "medial epicondyle (ESTIMATE: on the HU axis, thoracoscapular width)",
}


def isb_thorax_axes(ij, px, c7, t8):
    """Rows: the ISB thorax axes x, y, z (Wu et al. 2005) in the frame the points are given in."""
    lower = scale(add(px, t8), 0.5)
    y = unit(sub(scale(add(ij, c7), 0.5), lower))
    z = unit(cross(sub(c7, ij), sub(lower, ij)))
    x = unit(cross(y, z))
    return [x, cross(z, x), z]


def triangle_axes(ac, ts, ai):
    z = unit(sub(ac, ts))
    x = unit(cross(sub(ai, ac), z))
    return [x, cross(z, x), z]


def add_isb_landmarks(bodies):
    fmt = lambda p: [f"{v:.6f}" for v in p]
    th = TSM_THORAX
    axes = isb_thorax_axes(th["IJ"], th["PX"], th["C7"], th["T8"])
    for name in ("PX", "C7", "T8"):
        bodies["Thorax"].landmarks.append((name, fmt(mat_vec(axes, sub(th[name], th["IJ"]))), "estimate"))
    scap, ts_ = bodies["Scapula"], TSM_SCAPULA
    ours = [scap.landmark(n) for n in ("AC", "TS", "AI")]
    a_tsm, a_ours = triangle_axes(ts_["AC"], ts_["TS"], ts_["AI"]), triangle_axes(*ours)
    k = norm(sub(ours[0], ours[1])) / norm(sub(ts_["AC"], ts_["TS"]))
    local = scale(mat_vec(a_tsm, sub(ts_["AA"], ts_["AC"])), k)
    scap.landmarks.append(("AA", fmt(add(ours[0], mat_t_vec(a_ours, local))), "estimate"))
    hum = bodies["Humerus"]
    huc = hum.landmark("HUC")
    axis = unit(sub(hum.landmark("PHUC"), huc))
    half = 0.5 * norm(sub(TSM_EPICONDYLES["EL"], TSM_EPICONDYLES["EM"]))
    hum.landmarks.append(("EL", fmt(add(huc, scale(axis, half))), "estimate"))
    hum.landmarks.append(("EM", fmt(sub(huc, scale(axis, half))), "estimate"))


# Landmarks that are not joint or contact points: Table 4 of the paper (ISB, Wu et al. 2005).
LANDMARK_DESCRIPTIONS = {
    "IJ": "deepest point of the incisura jugularis",
    "TS": "trigonum spinae scapulae",
    "AI": "angulus inferior",
    "US": "most caudal-medial point on the ulnar styloid",
    "RS": "most caudal-lateral point on the radial styloid",
}

# Scapulothoracic contact: two scapula points on the rib-cage ellipsoid; each projected
# point is paired with the bony landmark it is the projection of.
CONTACT_POINTS = [("TS_proj", "TS"), ("AI_proj", "AI")]


# ---- small vector helpers -------------------------------------------------------------

def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def mat_vec(R, v):
    return [dot(row, v) for row in R]


def mat_t_vec(R, v):
    return [sum(R[i][j] * v[i] for i in range(3)) for j in range(3)]


def angle_deg(a, b):
    c = dot(a, b) / (norm(a) * norm(b))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


# ---- reading the tables ---------------------------------------------------------------

class Body:
    def __init__(self, row):
        self.paper_name = row["body"]
        self.name = BODY_NAMES[self.paper_name]
        self.row = row  # the printed strings, copied into the YAML unchanged
        self.mass = row["mass_kg"]
        self.inertia = [row["Ixx_kgm2"], row["Iyy_kgm2"], row["Izz_kgm2"]]
        self.com = [row["com_x_m"], row["com_y_m"], row["com_z_m"]]
        self.axes = {a: [row[f"{a}_axis_{c}"] for c in "xyz"] for a in "xyz"}
        self.note = row["note"]
        # R_GB: the Table 3 axes are its columns.
        cols = [[float(v) for v in self.axes[a]] for a in "xyz"]
        self.R = [[cols[j][i] for j in range(3)] for i in range(3)]
        self.r = [float(v) for v in self.com]
        self.landmarks = []  # (name, [strings], note)

    def to_global(self, p):
        return add(self.r, mat_vec(self.R, p))

    def to_local(self, p_G):
        return mat_t_vec(self.R, sub(p_G, self.r))

    def landmark(self, name):
        for n, xyz, _ in self.landmarks:
            if n == name:
                return [float(v) for v in xyz]
        raise KeyError(f"{self.name} has no landmark {name}")


def read_tables():
    with open(SOURCE_DIR / "bodies.csv", newline="") as f:
        bodies = [Body(row) for row in csv.DictReader(f)]
    by_paper_name = {b.paper_name: b for b in bodies}
    with open(SOURCE_DIR / "landmarks.csv", newline="") as f:
        for row in csv.DictReader(f):
            body = by_paper_name[row["frame"]]
            body.landmarks.append((row["landmark"], [row["x_m"], row["y_m"], row["z_m"]], row["note"]))
    if [b.name for b in bodies] != list(BODY_NAMES.values()):
        sys.exit("bodies.csv: unexpected body rows " + str([b.paper_name for b in bodies]))
    return {b.name: b for b in bodies}


# ---- the rib-cage ellipsoid -----------------------------------------------------------

def ellipsoid_semi_axes(bodies):
    """Semi-axes (a, b, c) of the rib-cage ellipsoid along the rib-cage x, y, z axes.

    The paper gives the ellipsoid's centre (the rib-cage COM) and axes (the rib-cage frame)
    but not its semi-axes. Two facts pin them down:
      1. TS_proj and AI_proj lie on the surface: sum_i u_i^2 w_i = 1 for each point, with
         u the point in the rib-cage frame and w = (1/a^2, 1/b^2, 1/c^2). Two linear
         equations in w leave a one-parameter family, parametrised here by w_x.
      2. Assumed: TS_proj and AI_proj are the closest-point (normal) projections of TS and
         AI, so TS - TS_proj and AI - AI_proj are along the surface normal (w_x u_x,
         w_y u_y, w_z u_z) at the projected point.
    We keep (1) exactly and choose w_x to minimise the sum of the squared angles between
    the normals and the projection directions (golden-section search after a scan).
    Returns (semi_axes, diagnostics).
    """
    rib, scap = bodies["RibCage"], bodies["Scapula"]
    pts = []
    for proj, bony in CONTACT_POINTS:
        u = rib.to_local(scap.to_global(scap.landmark(proj)))
        d = mat_t_vec(rib.R, mat_vec(scap.R, sub(scap.landmark(bony), scap.landmark(proj))))
        pts.append((proj, bony, u, d))
    (_, _, u1, _), (_, _, u2, _) = pts
    det = u1[1] ** 2 * u2[2] ** 2 - u1[2] ** 2 * u2[1] ** 2

    def family(wx):
        r1, r2 = 1.0 - u1[0] ** 2 * wx, 1.0 - u2[0] ** 2 * wx
        wy = (r1 * u2[2] ** 2 - r2 * u1[2] ** 2) / det
        wz = (u1[1] ** 2 * r2 - u2[1] ** 2 * r1) / det
        return [wx, wy, wz]

    def cost(wx):
        w = family(wx)
        if min(w) <= 0.0:
            return math.inf
        return sum(math.radians(angle_deg([w[i] * u[i] for i in range(3)], d)) ** 2 for _, _, u, d in pts)

    # Scan a from 0.03 m to 3 m (log-spaced), then refine around the best value.
    n = 4000
    grid = [1.0 / (0.03 * (100.0 ** (k / n))) ** 2 for k in range(n + 1)]
    costs = [cost(wx) for wx in grid]
    k = min(range(len(grid)), key=costs.__getitem__)
    if k == 0 or k == n:
        sys.exit("ellipsoid fit: the best semi-axis a lies at the end of the scanned range")
    lo, hi = grid[k + 1], grid[k - 1]
    g = (math.sqrt(5.0) - 1.0) / 2.0
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f1, f2 = cost(x1), cost(x2)
    for _ in range(200):
        if f1 < f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - g * (hi - lo)
            f1 = cost(x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + g * (hi - lo)
            f2 = cost(x2)
    w = family(0.5 * (lo + hi))
    semi = [1.0 / math.sqrt(wi) for wi in w]

    # Diagnostics: each point alone (on the surface, normal exactly along d) gives
    # w = (d_i/u_i) / (u.d); their axis ratios show how well the assumption holds.
    single = []
    for proj, bony, u, d in pts:
        t = dot(u, d)
        wj = [d[i] / u[i] / t for i in range(3)]
        single.append((proj, bony, [wj[0] / wj[2], wj[1] / wj[2]], norm(sub(scap.landmark(bony), scap.landmark(proj)))))
    return semi, {"points": pts, "single": single}


def surface_check(semi, pts):
    """Per point: scaled surface residual (m, as the C++ constraint measures it) and normal angle (deg)."""
    rho = (semi[0] * semi[1] * semi[2]) ** (1.0 / 3.0)
    out = []
    for proj, bony, u, d in pts:
        phi = 0.5 * rho * (sum((u[i] / semi[i]) ** 2 for i in range(3)) - 1.0)
        normal = [u[i] / semi[i] ** 2 for i in range(3)]
        out.append((proj, bony, phi, angle_deg(normal, d)))
    return out


# ---- the rib-cage ellipsoid fitted to bone-pin scapula poses (README section 4.2) ------------
#
# The derived ellipsoid above passes through the paper's contact points at the paper's
# reference pose, but a scapula gliding on it cannot follow measured girdle motion (it stays
# 20-35 deg more protracted than bone pins). The model's ellipsoid is therefore FITTED: the
# scapula poses that the bone-pin means of Ludewig et al. (2009) prescribe (SC and ST angles
# in three planes, 30-120 deg of elevation, 57 poses; AC placed by the model's clavicle) carry
# TS_proj and AI_proj to 114 points; centre and semi-axes (axes: the rib-cage frame's) minimise
# their squared radial distances from the surface. Then the reference pose's scapula is turned
# about AC, as little as possible, until both contact points lie on the fitted surface; the
# arm follows GH (translated, orientations kept).

BONEPIN_DIR = SOURCE_DIR / "bonepin-ludewig2009"
BONEPIN_PLANES = ["Frontal", "Scapular", "Sagittal"]
BONEPIN_SC = ["protraction", "elevation", "rotation"]
BONEPIN_ST = ["protraction", "medRotation", "tilt"]


def rot_axis(axis, deg):
    c, s_ = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    if axis == 0:
        return [[1, 0, 0], [0, c, -s_], [0, s_, c]]
    if axis == 1:
        return [[c, 0, s_], [0, 1, 0], [-s_, 0, c]]
    return [[c, -s_, 0], [s_, c, 0], [0, 0, 1]]


def mat_mul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(A):
    return [[A[j][i] for j in range(3)] for i in range(3)]


def columns(x, y, z):
    return [[x[i], y[i], z[i]] for i in range(3)]


def yxz(deg):
    return mat_mul(mat_mul(rot_axis(1, deg[0]), rot_axis(0, deg[1])), rot_axis(2, deg[2]))


def solve_linear(A, b):
    """Gaussian elimination with partial pivoting (small dense systems)."""
    n = len(b)
    M = [row[:] + [b[i]] for i, row in enumerate(A)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        M[c], M[p] = M[p], M[c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            for k in range(c, n + 1):
                M[r][k] -= f * M[c][k]
    x = [0.0] * n
    for r in reversed(range(n)):
        x[r] = (M[r][n] - sum(M[r][k] * x[k] for k in range(r + 1, n))) / M[r][r]
    return x


def isb_frames(bodies):
    """ISB clavicle frame (at the reference pose) and Ludewig's scapula frame, as R_BF (body axes)."""
    clav, scap = bodies["Clavicle"], bodies["Scapula"]
    z = unit(sub(clav.to_global(clav.landmark("AC")), clav.to_global(clav.landmark("SC"))))
    x = unit(cross([0.0, 1.0, 0.0], z))
    R_GF = columns(x, cross(z, x), z)
    R_clav = mat_mul(transpose(clav.R), R_GF)
    ac, ts, ai = (scap.landmark(n) for n in ("AC", "TS", "AI"))
    zs = unit(sub(ac, ts))
    xs = unit(cross(sub(ts, ai), sub(ac, ai)))
    R_scap = columns(xs, cross(zs, xs), zs)
    return R_clav, R_scap


def read_bonepin():
    """[(plane, elevation_deg, sc_deg[3], st_deg[3])] from the Ludewig et al. (2009) tables."""
    def table(joint, dof, plane):
        with open(BONEPIN_DIR / f"{joint}_{dof}_elevation{plane}.csv", newline="") as f:
            return [(float(e), float(a)) for e, a in csv.reader(f)]
    out = []
    for plane in BONEPIN_PLANES:
        sc = [table("SC", d, plane) for d in BONEPIN_SC]
        st = [table("ST", d, plane) for d in BONEPIN_ST]
        for k, (e, _) in enumerate(sc[0]):
            out.append((plane, e, [t[k][1] for t in sc], [t[k][1] for t in st]))
    return out


def scapula_pose(bodies, sc_deg, st_deg):
    """(AC global, R_GS) of the scapula that SC and ST ISB angles (deg) prescribe, AC placed by
    the model's clavicle."""
    clav = bodies["Clavicle"]
    R_clav, R_scap = isb_frames(bodies)
    R_C = mat_mul(yxz(sc_deg), transpose(R_clav))
    ac_G = add(clav.to_global(clav.landmark("SC")), mat_vec(R_C, sub(clav.landmark("AC"), clav.landmark("SC"))))
    return ac_G, mat_mul(yxz(st_deg), transpose(R_scap))


def bonepin_contact_points(bodies):
    """The contact points (rib-cage frame) at every bone-pin pose: [(plane, elevation, name, u)]."""
    scap, rib = bodies["Scapula"], bodies["RibCage"]
    out = []
    for plane, e, sc, st in read_bonepin():
        ac_G, R_S = scapula_pose(bodies, sc, st)
        for proj, _ in CONTACT_POINTS:
            p_G = add(ac_G, mat_vec(R_S, sub(scap.landmark(proj), scap.landmark("AC"))))
            out.append((plane, e, proj, rib.to_local(p_G)))
    return out


def radial_distance(centre, semi, u):
    """Signed distance along the ray from the centre (m): (rho - 1) |u - c| / rho."""
    d = sub(u, centre)
    rho = math.sqrt(sum((d[i] / semi[i]) ** 2 for i in range(3)))
    return (rho - 1.0) * norm(d) / rho


def numeric_jacobian(f, x, h=1e-7):
    """Central differences of the vector function f at x: one column per variable (J[j][k])."""
    J = []
    for j in range(len(x)):
        xp, xm = list(x), list(x)
        xp[j] += h
        xm[j] -= h
        J.append([(a - b) / (2 * h) for a, b in zip(f(xp), f(xm))])
    return J


def fit_ellipsoid(points, start):
    """Centre and semi-axes minimising the squared radial distances (Levenberg-Marquardt)."""
    def residuals(x):
        return [radial_distance(x[:3], x[3:], u) for u in points]

    def sse(x):
        return sum(r * r for r in residuals(x))

    x, lam = list(start), 1e-3
    for _ in range(200):
        r = residuals(x)
        J = numeric_jacobian(residuals, x)
        A = [[sum(J[i][k] * J[j][k] for k in range(len(r))) for j in range(6)] for i in range(6)]
        g = [sum(J[i][k] * r[k] for k in range(len(r))) for i in range(6)]
        f0 = sum(v * v for v in r)
        while True:
            Ad = [[A[i][j] + (lam * A[i][i] if i == j else 0.0) for j in range(6)] for i in range(6)]
            dx = solve_linear(Ad, [-v for v in g])
            xn = [a + b for a, b in zip(x, dx)]
            if min(xn[3:]) > 0 and sse(xn) < f0:
                x, lam = xn, lam * 0.3
                break
            lam *= 10.0
            if lam > 1e12:
                return x
        if max(abs(v) for v in dx) < 1e-12:
            break
    return x


def rotation_vector_matrix(w):
    th = norm(w)
    if th < 1e-15:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    k = scale(w, 1.0 / th)
    K = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]]
    KK = mat_mul(K, K)
    return [[(1.0 if i == j else 0.0) + math.sin(th) * K[i][j] + (1 - math.cos(th)) * KK[i][j] for j in range(3)]
            for i in range(3)]


def seat_scapula(bodies, centre, semi):
    """Turns the reference scapula about AC (least rotation, Gauss-Newton on the minimum-norm
    step) until both contact points lie on the ellipsoid; the humerus, ulna and radius move with
    GH. Returns the rotation angle (deg) and the GH displacement (m)."""
    scap, rib = bodies["Scapula"], bodies["RibCage"]
    ac_G = scap.to_global(scap.landmark("AC"))
    R0, r0 = scap.R, scap.r
    gh0 = scap.to_global(scap.landmark("GH"))
    w = [0.0, 0.0, 0.0]

    def phi(w):
        R = mat_mul(rotation_vector_matrix(w), R0)
        out = []
        for proj, _ in CONTACT_POINTS:
            p = add(ac_G, mat_vec(R, sub(scap.landmark(proj), scap.landmark("AC"))))
            out.append(radial_distance(centre, semi, rib.to_local(p)))
        return out

    for _ in range(50):
        f = phi(w)
        if max(abs(v) for v in f) < 1e-12:
            break
        J = numeric_jacobian(phi, w)
        JJt = [[sum(J[k][i] * J[k][j] for k in range(3)) for j in range(2)] for i in range(2)]
        y = solve_linear(JJt, [-v for v in f])
        w = add(w, [sum(J[k][i] * y[i] for i in range(2)) for k in range(3)])
    Rw = rotation_vector_matrix(w)
    scap.R = mat_mul(Rw, R0)
    scap.r = add(ac_G, mat_vec(Rw, sub(r0, ac_G)))
    gh1 = scap.to_global(scap.landmark("GH"))
    shift = sub(gh1, gh0)
    for name in ("Humerus", "Ulna", "Radius"):
        bodies[name].r = add(bodies[name].r, shift)
    return math.degrees(norm(w)), shift


def cubic_fit(xs, ys):
    """Least-squares cubic in x (normal equations; 19 points, well conditioned on [-1, 1])."""
    A = [[sum(x ** (i + j) for x in xs) for j in range(4)] for i in range(4)]
    b = [sum(y * x ** i for x, y in zip(xs, ys)) for i in range(4)]
    return solve_linear(A, b)


def bonepin_curve(coeffs, elevation_deg):
    """The rhythm curve of motion/bonepin_rhythm.cpp: the cubic in x = (e - 75)/45 on [30, 120] deg,
    continued outside by its second-order Taylor polynomial at the end."""
    x = (elevation_deg - 75.0) / 45.0
    value = lambda t: sum(c * t ** i for i, c in enumerate(coeffs))
    if -1.0 <= x <= 1.0:
        return value(x)
    end = -1.0 if x < -1.0 else 1.0
    slope = coeffs[1] + 2 * coeffs[2] * end + 3 * coeffs[3] * end * end
    curvature = 2 * coeffs[2] + 6 * coeffs[3] * end
    return value(end) + slope * (x - end) + 0.5 * curvature * (x - end) ** 2


def bonepin_scapula_poses(bodies, elevations_deg):
    """(AC global, R_GS) of the rhythm's prescribed scapula in each plane at each elevation."""
    data = read_bonepin()
    out = []
    for plane in BONEPIN_PLANES:
        rows = [r for r in data if r[0] == plane]
        xs = [(r[1] - 75.0) / 45.0 for r in rows]
        fits = [cubic_fit(xs, [r[2][k] for r in rows]) for k in range(3)] + \
               [cubic_fit(xs, [r[3][k] for r in rows]) for k in range(3)]
        for e in elevations_deg:
            angles = [bonepin_curve(c, e) for c in fits]
            out.append(scapula_pose(bodies, angles[:3], angles[3:]))
    return out


def fitted_ellipsoid(bodies, derived_semi):
    """Fit (rib-cage frame), then seat the reference scapula on it; returns (centre, semi, diagnostics)."""
    pts = bonepin_contact_points(bodies)
    x = fit_ellipsoid([u for _, _, _, u in pts], [0.0, 0.0, 0.0] + list(derived_semi))
    centre = [round(v, 7) for v in x[:3]]
    semi = [round(v, 7) for v in x[3:]]
    dist = [radial_distance(centre, semi, u) for _, _, _, u in pts]
    rms = math.sqrt(sum(d * d for d in dist) / len(dist))
    per_plane = {}
    for (plane, _, _, _), d in zip(pts, dist):
        per_plane.setdefault(plane, []).append(abs(d))
    turn_deg, shift = seat_scapula(bodies, centre, semi)
    return centre, semi, {"rms": rms, "max": max(abs(d) for d in dist), "count": len(dist),
                          "per_plane_max": {k: max(v) for k, v in per_plane.items()},
                          "turn_deg": turn_deg, "gh_shift": shift}


# ======================================================================================
# The muscle part: Table 5 paths (37 segments, 21 muscles) and Hill parameters
# ======================================================================================
#
# Two-stage regeneration (models/quental2012/README.md, section 6):
#   stage 1  this script writes the model; the parameters need each segment's path length at
#            the reference pose (wrap included) and its range over the default abduction, which
#            only the C++ path engine computes, so they are read from
#            models/quental2012/source/reference_path_lengths.csv;
#   stage 2  build/girdle model reference-lengths models/quental2012.yaml \
#                --out models/quental2012/source/reference_path_lengths.csv
#            writes that file from the paths of the model (the parameters do not enter it).
# The paths do not depend on the parameters, so when a path changes: run stage 1 with
# --bootstrap (provisional parameters from straight-line lengths), stage 2, then stage 1.
# The script refuses a lengths file whose straight-line lengths disagree with the paths it
# writes (a stale file).

MUSCLE_PATHS_CSV = SOURCE_DIR / "muscle_paths.csv"
PARAMETER_SOURCES_CSV = SOURCE_DIR / "muscle_parameter_sources.csv"


# Table 5 segment -> muscle (group). 21 muscles: rhomboid minor and major are one muscle,
# "rhomboids", as in the paper's count of 21 (reference README typo #15).
MUSCLE_OF_SEGMENT = {
    "SBCL": "subclavius",
    "SRAs": "serratus_anterior", "SRAm": "serratus_anterior", "SRAi": "serratus_anterior",
    "TRPc": "trapezius", "TRPc7": "trapezius", "TRPt1": "trapezius", "TRPt": "trapezius",
    "LVS": "levator_scapulae",
    "RMN": "rhomboids", "RMJt2": "rhomboids", "RMJt3": "rhomboids",
    "PMN": "pectoralis_minor",
    "PMJc": "pectoralis_major", "PMJs": "pectoralis_major", "PMJr": "pectoralis_major",
    "LTDt": "latissimus_dorsi", "LTDl": "latissimus_dorsi", "LTDi": "latissimus_dorsi",
    "DLTc": "deltoid", "DLTa": "deltoid", "DLTs": "deltoid",
    "SUPR": "supraspinatus",
    "INFR": "infraspinatus",
    "SBSC": "subscapularis",
    "TMN": "teres_minor",
    "TMJ": "teres_major",
    "CRCB": "coracobrachialis",
    "TRClg": "triceps", "TRCm": "triceps", "TRClt": "triceps",
    "BICs": "biceps", "BICl": "biceps",
    "BRA": "brachialis",
    "BRD": "brachioradialis",
    "SUP": "supinator",
    "PRNT": "pronator_teres",
}

# Parameter rule (reference/muscle-parameters.md, "Decided").
SPECIFIC_TENSION_PA = 0.33e6     # rule 5: sigma = F0/PCSA = 33 N/cm^2
MAX_CONTRACTION_VELOCITY = 10.0  # rule 6: L0/s
# Time constants: seed 001's text gives none; its published model (the TSM .osim,
# reference/muscle-parameters.md section 1.2) uses 0.01 s / 0.04 s for every muscle.
ACTIVATION_TIME_CONSTANT_S = 0.01
DEACTIVATION_TIME_CONSTANT_S = 0.04
# Rule 3's check over the default abduction. DEVIATION (models/quental2012/README.md section 6):
# the Decided rule's 0.5 <= l~ <= 1.6 fits Thelen's curves (f_L(0.5) = 0.57), not the De Groote
# curves this model uses, on which f_L(0.5) = 0.054 and f_PE(1.6) = 1.0: a fibre at either end
# can neither act nor stay passive, while the paper reports passive contributions negligible
# over this motion. girdle keeps f_L >= 0.52 and f_PE <= 1.8 % over the abduction.
WORKING_RANGE = (0.65, 1.1)
ADJUSTMENT_STEP = 0.02           # rule 3: L0 up 2 %, LTs down by the same length
MAX_ADJUSTMENTS = 60
LENGTH_TOLERANCE_M = 5e-6        # straight-line lengths: this script vs the C++ engine

# ---- the Table 5 typos (reference/quental2012/README.md, "Suspected typos") ----------
# Every item of the reference list, with what this model does about it. The numbers are the
# reference README's; items 7, 13, 14 and 16 concern the skeleton or missing data and are
# handled there (this script's skeleton part, models/quental2012/README.md).
TYPO_DECISIONS = {
    1: ("LTDt first (thorax) cylinder, x axis printed (0.982399, 0.041482, 0.182131)",
        "CORRECTED to x = (-0.982399, 0.041482, 0.182131): y x z reproduces the printed x except "
        "for this sign; with it the triad is orthonormal to 1e-6 (det +1), as printed det = -0.93. "
        "The cylinder uses only its z axis, which agrees with the corrected triad, so the path is "
        "the same either way; the file must hold a rotation."),
    2: ("BICs first (scapula) cylinder, y axis printed (0.468255, 0.672356, -0.537345)",
        "CORRECTED: frame rebuilt from the printed z (the axis, unit to 2e-7) and x (made "
        "orthogonal to z), y = z x x = (0.468185, 0.672378, -0.573333); the reference's digit-swap "
        "reading -0.57335 agrees to 2e-5. The printed x is itself 3.4e-5 off unit length, so no "
        "one-digit fix makes the triad orthonormal. Only z enters the cylinder: no effect on the path."),
    3: ("TMN stub, y axis y component printed -0.221267 (y.z = -4.3e-5)",
        "CORRECTED (minor): frame rebuilt from the printed z and x, y = z x x (y_y = -0.221222). "
        "The stub is symmetric about z, so the path does not change."),
    4: ("LTDl/LTDi humerus cylinder: printed triad off-orthogonal by 5.7e-3 (y.z)",
        "KEPT the printed z axis (normalised, |z| - 1 = -2e-5); x made orthogonal to it and "
        "y = z x x (x, y move by up to 5.6e-3). No single-digit change fixes the triad, so the error "
        "is probably in the source data; the cylinder uses only z, so the path is as printed."),
    5: ("INFR stub printed in the Scapula frame",
        "CORRECTED to the Humerus frame: read there the centre is 5.5 mm from the humeral-head "
        "centre (TMN's humeral stub: 4.7 mm) and one radius (25 mm) from the muscle line; read in "
        "the scapula frame it is 161 mm from the muscle line (radius 25.5 mm), where it cannot act."),
    6: ("TRClg second (humerus) cylinder: z axis not printed",
        "COMPLETED z = x x y = (0.133099, 0.061723, 0.989179) (right-handed); the printed x and y are "
        "orthonormal to 3e-7."),
    7: ("Table 3 ulna z_x printed with 7 decimals (-0.2159271)",
        "KEPT as printed (skeleton): it agrees with x x y to rounding."),
    8: ("BICl via point z printed 0.0130018 (7 decimals)",
        "KEPT as printed: the point lies 0.35 mm outside the humeral-head sphere, which is where a "
        "via point after a sphere belongs; 0.13 would put it 12 cm off the bone."),
    9: ("Stub obstacles (DLTc, DLTa, DLTs, INFR, TMN) have no cylinder length",
        "KEPT (no length) with girdle's reading (geometry/stub_wrap.hpp, docs/wrapping.md): a "
        "semi-infinite cylinder from the printed centre along -z, capped by the hemisphere z >= 0 "
        "about the centre. The data support it: TMN's insertion lies on the cylinder surface below "
        "the centre, and DLTs's humeral via point above the centre, outside the cap but within the "
        "cylinder's radius, which the opposite direction would put inside the stub."),
    10: ("BICl sphere has no axes printed",
         "KEPT: a sphere needs none (it wraps the short way, in the plane of its two end points and "
         "the centre), so the file gives none; its centre is Humerus GH and its radius 24.25 mm."),
    11: ("RMN and RMJt2 share the cylinder centre and axes but print diameters 0.14166 and 0.15166",
         "KEPT both as printed: they are different muscles and each origin lies just outside its own "
         "radius (RMN 0.2 mm, RMJt2 1.7 mm at the reference pose), as Garner & Pandy's fits place "
         "origins; nothing shows that either digit is wrong."),
    12: ("Diameters printed with mixed precision (0.0441, 0.0946, 0.1412, -0.140, -0.209, 0.058, 0.1029)",
         "KEPT as printed (trailing zeros of -0.140 written as printed)."),
    13: ("Table 1 Izz printed with 7 decimals", "KEPT as printed (skeleton)."),
    14: ("Table 1 gaps (no rib-cage row, thorax '-')", "Skeleton: mass 0 for both welded bodies."),
    15: ("21 muscles vs 22 names (rhomboid minor and major)",
         "21 muscles: rhomboid minor (RMN) and major (RMJt2, RMJt3) form the muscle 'rhomboids'."),
    16: ("Missing parameters (muscle parameters of Garner & Pandy 2003, rib-cage semi-axes, ...)",
         "Muscle parameters by the Decided rule of reference/muscle-parameters.md (below); "
         "semi-axes derived in the skeleton part."),
    17: ("LTDl printed twice (page-break artefact, identical copies)", "KEPT once (as the CSV has it)."),
    18: ("TRPc insertion printed in the Scapula frame (found by girdle, not in the reference list)",
         "CORRECTED to the Clavicle frame: read there the point lies on the lateral third of the "
         "clavicle (at 77 % of SC -> AC, 24 mm from its axis, postero-superior), where the "
         "clavicular trapezius of Garner & Pandy inserts; read in the scapula frame it floats 46 mm "
         "behind the scapular plane (no other scapular attachment is more than 34 mm off it). With "
         "it on the scapula no muscle can roll the clavicle backwards about SC -> AC, which spherical "
         "SC and AC joints leave to the muscles: gravity alone then makes every frame infeasible."),
}

# Which path element each decision touches: (segment, element index, part) -> typo number.
AXES_DECISIONS = {("LTDt", 2, "first"): 1, ("BICs", 2, "first"): 2, ("TMN", 3, ""): 3,
                  ("LTDl", 3, "second"): 4, ("LTDi", 3, "second"): 4, ("TRClg", 3, "second"): 6}
FRAME_CORRECTIONS = {("INFR", 3): ("Humerus", 5), ("TRPc", 3): ("Clavicle", 18)}


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def scale(a, s):
    return [x * s for x in a]


def unit(a):
    return scale(a, 1.0 / norm(a))


def obstacle_frame(x, z):
    """The obstacle frame as geometry/path_definition.hpp obstacleFrameFromAxes builds it:
    z normalised (the axis), x made orthogonal to z and normalised, y = z x x."""
    zu = unit(z)
    xu = unit(sub(x, scale(zu, dot(x, zu))))
    return xu, cross(zu, xu), zu


def triad_error(x, y, z):
    return max(abs(dot(x, x) - 1), abs(dot(y, y) - 1), abs(dot(z, z) - 1),
               abs(dot(x, y)), abs(dot(x, z)), abs(dot(y, z)))


def fmt6(values):
    return "[" + ", ".join(f"{v:.6f}" for v in values) + "]"


class PathElementRow:
    def __init__(self, row):
        self.row = row
        self.index = int(row["element_index"])
        self.kind = row["element_kind"]
        self.part = row["double_cylinder_part"]
        self.frame = row["frame"]
        self.xyz = [row["x_m"], row["y_m"], row["z_m"]]
        self.axes = {a: [row[f"{a}_axis_{c}"] for c in "xyz"] for a in "xyz"}
        self.diameter = row["diameter_m"]
        self.note = row["note"]

    def point(self):
        return [float(v) for v in self.xyz]


class Segment:
    def __init__(self, index, name, abbreviation):
        self.index = index
        self.paper_name = name
        self.name = abbreviation
        self.elements = []  # PathElementRow, printed order (a double cylinder is two rows)

    def fixed_points(self):
        return [e for e in self.elements if e.kind in ("origin", "via", "insertion")]


def read_muscle_paths():
    segments = []
    with open(MUSCLE_PATHS_CSV, newline="") as f:
        for row in csv.DictReader(f):
            if not segments or segments[-1].name != row["abbreviation"]:
                segments.append(Segment(int(row["segment_index"]), row["muscle_name"], row["abbreviation"]))
            segments[-1].elements.append(PathElementRow(row))
    names = [s.name for s in segments]
    if len(segments) != 37 or set(names) != set(MUSCLE_OF_SEGMENT):
        sys.exit("muscle_paths.csv: expected the 37 segments of Table 5, got " + ", ".join(names))
    return segments


def read_parameter_sources():
    with open(PARAMETER_SOURCES_CSV, newline="") as f:
        return {row["segment"]: row for row in csv.DictReader(f)}


def read_reference_lengths(path):
    if not path.exists():
        return None, []
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    header = [ln[1:].strip() for ln in lines if ln.startswith("#")]
    rows = list(csv.DictReader([ln for ln in lines if not ln.startswith("#")]))
    return {r["segment"]: r for r in rows}, header


def straight_length(bodies, segment):
    pts = [bodies[element_frame_name(segment, e)].to_global(e.point()) for e in segment.fixed_points()]
    return sum(norm(sub(b, a)) for a, b in zip(pts, pts[1:]))


def element_frame_name(segment, e):
    corrected = FRAME_CORRECTIONS.get((segment.name, e.index))
    return corrected[0] if corrected else e.frame


def axes_lines(segment, e, indent):
    """The axes to write for an obstacle row, and the comment lines that explain them."""
    printed = {a: ([float(v) for v in e.axes[a]] if "" not in e.axes[a] else None) for a in "xyz"}
    typo = AXES_DECISIONS.get((segment.name, e.index, e.part))
    comments = []
    if typo is None:
        x, y, z = printed["x"], printed["y"], printed["z"]
        err = triad_error(x, y, z)
        if err > 1e-5:
            sys.exit(f"{segment.name} element {e.index}: printed axes off by {err:.1e} without a decision")
        text = {a: "[" + ", ".join(e.axes[a]) + "]" for a in "xyz"}
        return text, comments
    what, decision = TYPO_DECISIONS[typo]
    comments.extend(wrap_words(f"Table 5 typo #{typo} (reference README): {what}. {decision}", 90 - indent))
    shown = {a: ("[" + ", ".join(e.axes[a]) + "]" if printed[a] else "not printed") for a in "xyz"}
    comments.append(f"printed: x {shown['x']}, y {shown['y']}, z {shown['z']}")
    if typo == 1:
        x = [-printed["x"][0]] + printed["x"][1:]
        y, z = printed["y"], printed["z"]
        if triad_error(x, y, z) > 2e-6:
            sys.exit("LTDt: the sign fix does not make the triad orthonormal")
        text = {"x": "[" + ", ".join(["-" + e.axes["x"][0]] + e.axes["x"][1:]) + "]",
                "y": "[" + ", ".join(e.axes["y"]) + "]", "z": "[" + ", ".join(e.axes["z"]) + "]"}
        return text, comments
    if typo == 6:
        x, y = printed["x"], printed["y"]
        z = cross(x, y)
        text = {"x": "[" + ", ".join(e.axes["x"]) + "]", "y": "[" + ", ".join(e.axes["y"]) + "]", "z": fmt6(z)}
        return text, comments
    x, y, z = obstacle_frame(printed["x"], printed["z"])
    return {"x": fmt6(x), "y": fmt6(y), "z": fmt6(z)}, comments


def wrap_words(text, width):
    lines, line = [], ""
    for word in text.split():
        if line and len(line) + 1 + len(word) > width:
            lines.append(line)
            line = word
        else:
            line = word if not line else line + " " + word
    if line:
        lines.append(line)
    return lines


# ---- parameters ----------------------------------------------------------------------

class Parameters:
    pass


def normalised_fibre_length(L, L0, LTs, alpha):
    """l~ of the rigid-tendon, constant-width muscle (muscles/muscle_state.hpp); 0 if slack."""
    x = L - LTs
    if x <= 0.0:
        return 0.0
    return math.hypot(x, L0 * math.sin(alpha)) / L0


def segment_parameters(segment, source, straight, lengths, rhomboid_split):
    """Apply the Decided rule to one segment. Returns a Parameters object."""
    p = Parameters()
    p.name = segment.name
    p.source = source["source"]
    p.source_note = source["note"]
    f0 = source["max_isometric_force_N"]
    if f0.startswith("split:"):
        total = float(f0.split(":")[1])
        share = rhomboid_split[segment.name]
        p.F0 = total * share
        p.F0_note = (f"rule 2: {total:g} N ({p.source}) split by straight-line length at the reference pose, "
                     f"share {share:.4f}")
    else:
        p.F0 = float(f0)
        p.F0_note = "ESTIMATE (rule 1: no public value)" if p.source == "estimate" else p.source
    p.L0_source = float(source["source_optimal_fibre_length_m"])
    p.LTs_source = float(source["source_tendon_slack_length_m"])
    p.pennation_deg_text = source["pennation_deg"]
    p.alpha = math.radians(float(p.pennation_deg_text))
    p.ratio = p.L0_source / (p.L0_source + p.LTs_source)  # r = L0/(L0 + LTs) of the source
    if lengths is None:
        p.Lref = straight
        p.Lmin = p.Lmax = None
        p.provisional = True
    else:
        p.Lref = float(lengths["reference_length_m"])
        p.Lmin = float(lengths["motion_min_length_m"])
        p.Lmax = float(lengths["motion_max_length_m"])
        p.provisional = False
    # Rule 3 with the pennation model of muscle_state.hpp: l~ = 1 needs L - LTs = L0 cos(alpha0)
    # (the fibre width L0 sin(alpha0) is constant), so with LTs/L0 = (1 - r)/r kept,
    # L0 = Lref / (cos(alpha0) + (1 - r)/r); for alpha0 = 0 this is L0 + LTs = Lref.
    k = (1.0 - p.ratio) / p.ratio
    p.L0 = p.Lref / (math.cos(p.alpha) + k)
    p.LTs = k * p.L0
    p.L0_rule, p.LTs_rule = p.L0, p.LTs
    p.adjustments = []
    p.shift = None   # (l~ min, l~ max, LTs) before the tendon shift, if one was made
    if not p.provisional:
        lo, hi = p.range()
        while not (lo >= WORKING_RANGE[0] - 1e-9 and hi <= WORKING_RANGE[1] + 1e-9):
            # First try moving the range without changing L0: the tendon takes up (or gives
            # back) the length that puts the violated end on its bound.
            bound, length = (WORKING_RANGE[1], p.Lmax) if hi > WORKING_RANGE[1] else (WORKING_RANGE[0], p.Lmin)
            shifted = length - math.sqrt((bound * p.L0) ** 2 - (p.L0 * math.sin(p.alpha)) ** 2)
            a, b = (normalised_fibre_length(L, p.L0, shifted, p.alpha) for L in (p.Lmin, p.Lmax))
            if shifted >= 0.0 and a >= WORKING_RANGE[0] - 1e-9 and b <= WORKING_RANGE[1] + 1e-9:
                p.shift = (lo, hi, p.LTs)
                p.LTs = shifted
                break
            # The range is wider than the window: Seth et al.'s step (L0 up 2 %, LTs down by
            # the same length along the tendon, step cos(alpha0), which keeps l~ = 1 at the
            # reference pose) narrows it. A tendon already at zero stays at zero (L0 alone
            # grows; the shift above then places the range).
            if len(p.adjustments) >= MAX_ADJUSTMENTS:
                sys.exit(f"{p.name}: l~ still {lo:.3f}-{hi:.3f} after {MAX_ADJUSTMENTS} adjustments")
            step = ADJUSTMENT_STEP * p.L0
            new_LTs = max(0.0, p.LTs - step * math.cos(p.alpha))
            p.adjustments.append((lo, hi))
            p.L0 += step
            p.LTs = new_LTs
            lo, hi = p.range()
    p.pcsa = p.F0 / SPECIFIC_TENSION_PA
    p.volume = p.pcsa * p.L0
    return p


def _range(self):
    if self.Lmin is None:
        return None, None
    values = [normalised_fibre_length(L, self.L0, self.LTs, self.alpha) for L in (self.Lmin, self.Lmax)]
    return min(values), max(values)


Parameters.range = _range


def rule_range(p):
    if p.Lmin is None:
        return None, None
    values = [normalised_fibre_length(L, p.L0_rule, p.LTs_rule, p.alpha) for L in (p.Lmin, p.Lmax)]
    return min(values), max(values)


# Thorax cylinders under the scapula (README section 5.3). With the scapula on the fitted rib
# cage, following bone-pin kinematics, the scapular attachments of six segments come up to
# 23 mm inside the thorax cylinders Table 5 gives for them (rib-cage surfaces built for the
# paper's more elevated, more protracted girdle). Each such cylinder's radius is reduced until
# every scapular attachment stays CLEARANCE_MARGIN_M outside it over the rhythm's prescribed
# poses (three planes, 5-120 deg of elevation; the margin covers the projection's departure
# from the prescription). Centre, axis and wrapping sense are kept.
CLEARANCE_MARGIN_M = 0.006
CLEARANCE_ELEVATIONS_DEG = list(range(5, 125, 5))


def adjust_rib_cage_cylinders(bodies, segments):
    scap = bodies["Scapula"]
    poses = bonepin_scapula_poses(bodies, CLEARANCE_ELEVATIONS_DEG)
    ac_S = scap.landmark("AC")
    for s in segments:
        ends = [e.point() for e in s.fixed_points() if element_frame_name(s, e) == "Scapula"]
        for e in s.elements:
            e.radius_change_m = 0.0
            if e.kind != "single_cylinder" or element_frame_name(s, e) != "Thorax" or not ends:
                continue
            centre = e.point()
            axis = unit([float(v) for v in e.axes["z"]])
            r = abs(float(e.diameter)) / 2.0
            nearest = math.inf
            for ac_G, R_S in poses:
                for p in ends:
                    d = sub(add(ac_G, mat_vec(R_S, sub(p, ac_S))), centre)
                    d = sub(d, scale(axis, dot(d, axis)))
                    nearest = min(nearest, norm(d))
            if nearest - r < CLEARANCE_MARGIN_M:
                e.radius_change_m = nearest - CLEARANCE_MARGIN_M - r
                e.nearest_m = nearest


def compute_muscles(bodies, bootstrap, config):
    segments = read_muscle_paths()
    sources = read_parameter_sources()
    lengths, lengths_header = read_reference_lengths(config.lengths_csv)
    straight = {s.name: straight_length(bodies, s) for s in segments}
    if lengths is not None:
        problems = []
        for s in segments:
            row = lengths.get(s.name)
            if row is None:
                problems.append(f"{s.name} missing")
            elif abs(float(row["straight_length_m"]) - straight[s.name]) > LENGTH_TOLERANCE_M:
                problems.append(f"{s.name} straight length {float(row['straight_length_m']):.6f} m there, "
                                f"{straight[s.name]:.6f} m here")
        if problems:
            if not bootstrap:
                sys.exit(f"{config.lengths_csv.relative_to(ROOT)} is stale ({'; '.join(problems[:3])}): "
                         f"run this script with --bootstrap, then {config.lengths_command}, then this script again")
            lengths = None
    elif not bootstrap:
        sys.exit(f"{config.lengths_csv.relative_to(ROOT)} is missing: run this script with --bootstrap, "
                 f"then {config.lengths_command}, then this script again")
    if bootstrap:
        lengths = None
    if config.bonepin:
        adjust_rib_cage_cylinders(bodies, segments)
    rh = ["RMJt2", "RMJt3"]
    rhomboid_split = {n: straight[n] / sum(straight[m] for m in rh) for n in rh}
    params = {s.name: segment_parameters(s, sources[s.name], straight[s.name],
                                         None if lengths is None else lengths[s.name], rhomboid_split)
              for s in segments}
    return segments, params, straight, lengths, lengths_header


def g6(x):
    return f"{x:.6g}"


def muscle_lines(bodies, segments, params, straight, lengths, lengths_header):
    out = []
    w = out.append
    w("muscles:")
    w("  # Table 5 of the paper (Appendix): 37 muscle segments of 21 muscles, Garner & Pandy (2000)")
    w("  # obstacle sets. Points and centres are in the frame of the body named by `body` (the frame")
    w("  # printed on the Table 5 row); axes are unit vectors in that frame, z = cylinder/stub axis.")
    w("  # The signed diameter is as printed: radius = |d|/2, and the sign is the wrapping sense about")
    w("  # +z (+ = counter-clockwise seen from +z, travelling from the point before the obstacle to")
    w("  # the one after it; docs/wrapping.md). Every Table 5 typo of reference/quental2012/README.md")
    w("  # is handled at its element (see also models/quental2012/README.md section 6):")
    for number in sorted(TYPO_DECISIONS):
        what, decision = TYPO_DECISIONS[number]
        lines = wrap_words(f"#{number} {what}: {decision}", 84)
        w("  #   " + lines[0])
        for ln in lines[1:]:
            w("  #     " + ln)
    w("  #")
    w("  # Parameters: reference/muscle-parameters.md, 'Decided' rule, per segment from")
    w("  # models/quental2012/source/muscle_parameter_sources.csv:")
    w("  #   F0 (rule 1, 2) as the sources file gives it (RMJt2/RMJt3 share 407.4 N by straight length);")
    w("  #   L0, LTs (rule 3): the source ratio r = L0/(L0 + LTs) kept, scaled so that l~ = 1 at the")
    w("  #     reference pose: L0 cos(alpha0) + LTs = reference path length (wrap included, from")
    w("  #     models/quental2012/source/reference_path_lengths.csv); for alpha0 = 0, L0 + LTs = length;")
    w("  #     then, until 0.65 <= l~ <= 1.1 over the default abduction (DEVIATION from the rule's")
    w("  #     0.5-1.6, models/quental2012/README.md section 6), a tendon shift (LTs moved, L0 kept)")
    w("  #     that puts the violated end on its bound, or, where the range is wider than that,")
    w("  #     2 % steps first (L0 up 2 %, LTs down by as much, times cos(alpha0) so that l~ stays 1")
    w("  #     at the reference pose); each step and shift is listed at its segment;")
    w("  #   pennation (rule 4) from the sources file; PCSA = F0/0.33 MPa, V = PCSA L0 (rule 5);")
    w("  #   vmax 10 L0/s (rule 6); activation/deactivation 0.01/0.04 s: seed 001's text gives no")
    w("  #     time constants, its published model (TSM) uses these for every muscle.")
    if lengths is None:
        w("  # PROVISIONAL: written with --bootstrap, L0 + LTs = the STRAIGHT-LINE length at the reference")
        w("  # pose and no abduction check. Run stage 2 and this script again (README section 6).")
    else:
        for ln in lengths_header:
            w("  # lengths file: " + ln)
    for s in segments:
        p = params[s.name]
        w("")
        w(f"  # ---- Table 5 segment {s.index}: {s.paper_name} ----")
        w(f"  - name: {s.name}")
        w(f"    muscle: {MUSCLE_OF_SEGMENT[s.name]}")
        w("    curves: degroote2016")
        w(f"    max_isometric_force_N: {g6(p.F0)}  # {p.F0_note}")
        if p.source_note and not p.F0_note.startswith("rule 2"):
            for ln in wrap_words("sources file note: " + p.source_note, 84):
                w(f"    # {ln}")
        length_what = ("straight-line length (PROVISIONAL)" if p.provisional
                       else "reference path length")
        w(f"    # source L0 {p.L0_source:g} m, LTs {p.LTs_source:g} m: r = {p.ratio:.4f}; {length_what} "
          f"{p.Lref:.6f} m")
        if not p.provisional:
            lo, hi = rule_range(p)
            w(f"    # by rule 3 alone: L0 {p.L0_rule:.7f} m, LTs {p.LTs_rule:.7f} m; l~ over the abduction "
              f"{lo:.3f}-{hi:.3f} (path {p.Lmin:.6f}-{p.Lmax:.6f} m)")
            factor = "" if p.alpha == 0.0 else f" x cos(alpha0) = {math.cos(p.alpha):.4f}"
            for k, (a, b) in enumerate(p.adjustments):
                w(f"    # ADJUSTED step {k + 1}: l~ was {a:.3f}-{b:.3f}; L0 +2 %, LTs down by as much{factor}")
            if p.adjustments:
                a, b = p.range() if not p.shift else p.shift[:2]
                w(f"    # after {len(p.adjustments)} step(s): l~ {a:.3f}-{b:.3f}")
            if p.shift:
                lo, hi = p.range()
                end = "longest" if p.LTs > p.shift[2] else "shortest"
                w(f"    # SHIFTED (README section 6): l~ was {p.shift[0]:.3f}-{p.shift[1]:.3f}; LTs {p.shift[2]:.7f} -> "
                  f"{p.LTs:.7f} m puts the {end} path of")
                w(f"    #   the abduction on the working range's bound; l~ now {lo:.3f}-{hi:.3f}, "
                  f"{normalised_fibre_length(p.Lref, p.L0, p.LTs, p.alpha):.3f} at the reference pose")
        w(f"    optimal_fibre_length_m: {p.L0:.7f}")
        w(f"    tendon_slack_length_m: {p.LTs:.7f}")
        w(f"    pennation_deg: {p.pennation_deg_text}  # rule 4, sources file")
        w(f"    max_contraction_velocity_L0_per_s: {MAX_CONTRACTION_VELOCITY:g}")
        w(f"    pcsa_m2: {g6(p.pcsa)}  # F0 / 0.33 MPa")
        w(f"    volume_m3: {g6(p.volume)}  # PCSA L0")
        w(f"    activation_time_constant_s: {ACTIVATION_TIME_CONSTANT_S:g}")
        w(f"    deactivation_time_constant_s: {DEACTIVATION_TIME_CONSTANT_S:g}")
        w(f"    path:  # straight-line length at the reference pose {straight[s.name]:.6f} m")
        rows = s.elements
        k = 0
        element_number = 0
        while k < len(rows):
            e = rows[k]
            element_number += 1
            if e.kind in ("origin", "via", "insertion"):
                note = ""
                if e.note:
                    note = "  # " + e.note
                corrected = FRAME_CORRECTIONS.get((s.name, e.index))
                if corrected:
                    what, decision = TYPO_DECISIONS[corrected[1]]
                    for ln in wrap_words(f"Table 5 typo #{corrected[1]} (reference README): {what}. {decision}", 84):
                        w(f"      # {ln}")
                    note = f"  # printed: {e.frame}"
                w(f"      - {{type: {e.kind}, body: {element_frame_name(s, e)}, point: [{', '.join(e.xyz)}]}}{note}")
                k += 1
                continue
            if e.kind == "sphere":
                w("      # sphere (the humeral head: centre = Humerus GH); no axes (Table 5 typo #10)")
                w(f"      - {{type: sphere, body: {e.frame}, centre_m: [{', '.join(e.xyz)}], diameter_m: {e.diameter}}}")
                k += 1
                continue
            if e.kind == "double_cylinder":
                first, second = rows[k], rows[k + 1]
                if (first.part, second.part) != ("first", "second"):
                    sys.exit(f"{s.name}: double cylinder rows out of order")
                w("      - type: double_cylinder")
                for label, part in (("first", first), ("second", second)):
                    w(f"        {label}:")
                    emit_obstacle_body(w, s, part, "          ")
                k += 2
                continue
            kind = "cylinder" if e.kind == "single_cylinder" else "stub"
            if kind == "stub":
                w("      # stub (sphere-capped cylinder): no length printed (Table 5 typo #9): a semi-infinite")
                w("      # cylinder from the centre along -z, capped by the hemisphere z >= 0 about the centre")
            w(f"      - type: {kind}")
            emit_obstacle_body(w, s, e, "        ")
            k += 1
    return out


def emit_obstacle_body(w, segment, e, indent):
    frame = element_frame_name(segment, e)
    corrected = FRAME_CORRECTIONS.get((segment.name, e.index))
    if corrected:
        what, decision = TYPO_DECISIONS[corrected[1]]
        for ln in wrap_words(f"Table 5 typo #{corrected[1]} (reference README): {what}. {decision}", 90 - len(indent)):
            w(f"{indent}# {ln}")
    w(f"{indent}body: {frame}" + (f"  # printed: {e.frame}" if corrected else ""))
    w(f"{indent}centre_m: [{', '.join(e.xyz)}]")
    text, comments = axes_lines(segment, e, len(indent))
    for c in comments:
        w(f"{indent}# {c}")
    w(f"{indent}axes: {{x: {text['x']}, y: {text['y']}, z: {text['z']}}}")
    note = ""
    if segment.name in ("RMN", "RMJt2"):
        note = "  # Table 5 typo #11: kept as printed"
    change = getattr(e, "radius_change_m", 0.0)
    if change:
        d = float(e.diameter)
        new = math.copysign(abs(d) + 2.0 * change, d)
        w(f"{indent}# radius {abs(d) / 2e-3:.1f} -> {abs(new) / 2e-3:.1f} mm (README 5.3): the scapular attachment comes")
        w(f"{indent}# {e.nearest_m * 1e3:.1f} mm from the axis over the bone-pin poses and stays {CLEARANCE_MARGIN_M * 1e3:.0f} mm outside")
        w(f"{indent}diameter_m: {new:.5f}  # printed {e.diameter}{note.replace('  #', ';')}")
    else:
        w(f"{indent}diameter_m: {e.diameter}{note}")


def parameter_report(segments, params):
    """A Markdown table of the parameters and the l~ check (for models/quental2012/README.md)."""
    lines = ["| segment | muscle | F0 (N) | r | L_ref (m) | L0 (m) | LTs (m) | α0 (°) | l̃ range, rule 3 | steps | LTs shift (m) | l̃ range, final |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in segments:
        p = params[s.name]
        lo0, hi0 = rule_range(p)
        lo, hi = p.range()
        rr = "–" if lo0 is None else f"{lo0:.3f}–{hi0:.3f}"
        fr = "–" if lo is None else f"{lo:.3f}–{hi:.3f}"
        cap = "–" if not p.shift else f"{p.shift[2]:.4f} → {p.LTs:.4f}"
        lines.append(f"| {s.name} | {MUSCLE_OF_SEGMENT[s.name]} | {p.F0:.1f} | {p.ratio:.3f} | {p.Lref:.4f} | "
                     f"{p.L0:.4f} | {p.LTs:.4f} | {p.pennation_deg_text} | {rr} | {len(p.adjustments)} | {cap} | {fr} |")
    return "\n".join(lines) + "\n"


# ---- writing the YAML ------------------------------------------------------------------

def landmark_role(bodies, body, name):
    """What a landmark is for, as a comment: the joint or contact that uses it, or Table 4."""
    for joint, kind, parent, child, pl, cl, long_name in JOINTS:
        for side_body, points in ((parent, pl), (child, cl)):
            if side_body != body or name not in points:
                continue
            if kind == "spherical":
                return f"{joint} joint centre ({long_name})"
            if name == points[0]:
                return f"{joint} hinge centre ({long_name})"
            b = bodies[body]
            dist = norm(sub(b.landmark(points[1]), b.landmark(points[0]))) * 1e3
            return f"second point on the {joint} hinge axis, {dist:.4f} mm from {points[0]}"
    for proj, bony in CONTACT_POINTS:
        if body == "Scapula" and name == proj:
            return f"printed '{bony} projected on the rib cage': scapulothoracic contact point"
    if (body, name) in ESTIMATED_LANDMARKS:
        return ESTIMATED_LANDMARKS[(body, name)]
    if (body, name) in ISB_ESTIMATES:
        return ISB_ESTIMATES[(body, name)]
    if name in LANDMARK_DESCRIPTIONS:
        return LANDMARK_DESCRIPTIONS[name] + " (Table 4)"
    return "Table 6"


def vec(strings):
    return "[" + ", ".join(strings) + "]"


def generate(config, bootstrap=False):
    bodies = read_tables()
    add_isb_landmarks(bodies)
    semi, diag = ellipsoid_semi_axes(bodies)
    semi_str = [f"{s:.7f}" for s in semi]
    semi_rounded = [float(s) for s in semi_str]
    checks = surface_check(semi_rounded, diag["points"])
    for proj, _, phi, ang in checks:
        if abs(phi) > 1e-6 or ang > 0.05:
            sys.exit(f"ellipsoid fit: {proj} is {phi * 1e3:.4f} mm off the surface, normal off by {ang:.4f} deg")
    if config.bonepin:
        centre, semi_fit, fit = fitted_ellipsoid(bodies, semi_rounded)
        for name in ("Scapula", "Humerus", "Ulna", "Radius"):
            bodies[name].seated = True
        add_ligament_landmarks(bodies)
    else:
        centre, semi_fit, fit = [0.0, 0.0, 0.0], semi_rounded, None

    out = []
    w = out.append
    w("# Quental et al. (2012) upper-limb model: the skeleton (bodies, joints, scapulothoracic contact)")
    w("# and the 37 muscle segments of Table 5 (21 muscles) with their Hill parameters.")
    w("#")
    w(f"# GENERATED by {SCRIPT} from models/quental2012/source/*.csv -- do not edit.")
    w(f"# Change the script or its sources and run: python3 {SCRIPT}")
    w("# (two stages when a muscle path changes: models/quental2012/README.md section 6).")
    w("#")
    w("# Source: C. Quental, J. Folgado, J. Ambrosio, J. Monteiro (2012). A multibody biomechanical")
    w("# model of the upper limb including the shoulder girdle. Multibody Syst Dyn 28:83-108.")
    w("#   Table 1: masses and principal moments of inertia   Table 2: centres of mass (global)")
    w("#   Table 3: body axes (direction cosines, global)      Table 6: bony landmarks (body frames)")
    w("#   Table 5: muscle paths (obstacle sets)")
    w("# Numbers are copied digit for digit as printed; the derived numbers are the rib-cage")
    w("# ellipsoid's semi-axes, the corrected Table 5 axes (each marked at its element) and the")
    w("# muscle parameters (rule at the muscles section). Derivation: models/quental2012/README.md.")
    w("#")
    w("# Frames: global = thorax frame (ISB: X anterior, Y superior, Z right, origin at IJ).")
    w("# Each body frame has its origin at the body's COM (Table 2) and the Table 3 axes, which are")
    w("# the columns of R_GB: p_G = position_m + R_GB p_B. Units: m, kg, kg m^2.")
    w("# Body names have no spaces: the paper's 'Rib cage' is RibCage.")
    w("#")
    if config.bonepin:
        w("# Configuration 'bonepin' (girdle's default model): the rib-cage ellipsoid FITTED to the scapula")
        w("# poses of bone-pin kinematics (Ludewig et al. 2009), the reference scapula seated on it, seven")
        w("# thorax cylinders under the scapula narrowed to clear it, and the conoid ligament as a")
        w("# tension-only force element (models/quental2012/README.md sections 4.2, 5.3, 9). The paper's")
        w("# form as printed is the built-in model quental2012-paper.")
    else:
        w("# Configuration 'paper': the paper's form as printed (7 bodies, 49 coordinates, 40 constraints,")
        w("# 9 degrees of freedom): derived rib-cage ellipsoid, Table 3 pose, Table 5 radii, no ligament.")
        w("# girdle's default model (quental2012) refits the rib cage to bone-pin kinematics.")
    w("")
    w("format_version: 1")
    w(f"name: {config.name}")
    w("gravity: [0.0, -9.80665, 0.0]  # m/s^2, along -Y (global Y is superior)")
    w("")
    w("bodies:")
    for b in bodies.values():
        w(f"  - name: {b.name}" + (f"  # paper: '{b.paper_name}'" if b.paper_name != b.name else ""))
        if b.mass == "":
            if b.name == "Thorax":
                w("    # Table 1 prints '-' for the thorax: no mass or inertia. The thorax is welded to")
                w("    # ground, so its mass does not enter the dynamics: mass 0 (the model warns 'massless').")
            else:
                w("    # Table 1 has no rib-cage row. The rib cage is welded to the thorax, so its mass does")
                w("    # not enter the dynamics: mass 0 (the model warns 'massless').")
            w("    mass_kg: 0.0")
            w("    inertia: {principal: [0.0, 0.0, 0.0]}")
        else:
            w(f"    mass_kg: {b.mass}  # Table 1")
            if b.name in ("Clavicle", "Scapula"):
                w("    # Table 1 principal moments; the paper: principal axes aligned with the body axes.")
            else:
                w("    # Table 1 principal moments. The paper takes their axes from its ref. [20] without")
                w("    # giving them; ASSUMED here to be the Table 3 body axes.")
            w(f"    inertia: {{principal: {vec(b.inertia)}}}  # Ixx, Iyy, Izz (kg m^2)")
        if getattr(b, "seated", False):
            # Seated on the fitted rib-cage ellipsoid (README section 4.2): the scapula turned
            # about AC, the arm moved with GH; the printed values are in the comments.
            w(f"    position_m: {vec([f'{v:.6f}' for v in b.r])}  # seated (README 4.2); Table 2: {vec(b.com)}")
            turned = b.name == "Scapula"
            w("    axes:  # " + ("seated (README 4.2); Table 3 in the comments" if turned else "Table 3 (unit vectors in global coordinates)"))
            for i, a in enumerate("xyz"):
                if turned:
                    w(f"      {a}: {vec([f'{b.R[r][i]:.6f}' for r in range(3)])}  # Table 3: {vec(b.axes[a])}")
                else:
                    w(f"      {a}: {vec(b.axes[a])}" + ("  # x component printed with 7 decimals" if b.name == "Ulna" and a == "z" else ""))
        else:
            w(f"    position_m: {vec(b.com)}  # Table 2 (COM, global)")
            w("    axes:  # Table 3 (unit vectors in global coordinates)")
            for a in "xyz":
                note = ""
                if b.name == "Ulna" and a == "z":
                    note = "  # x component printed with 7 decimals"
                w(f"      {a}: {vec(b.axes[a])}{note}")
        if b.name == "RibCage":
            w("    # The rib cage carries the scapulothoracic ellipsoid (see contacts); it has no landmarks.")
        if b.landmarks:
            w(f"    landmarks:  # Table 6 ({b.paper_name} frame)")
            for name, xyz, note in b.landmarks:
                w(f"      {name}: {vec(xyz)}  # {landmark_role(bodies, b.name, name)}")
        w("")

    w("joints:")
    w("  # The paper: the thorax is the global frame and the rib cage is stationary.")
    w("  - name: ThoraxFixed")
    w("    type: weld")
    w("    parent: ground")
    w("    child: Thorax")
    w("  - name: RibCageFixed")
    w("    type: weld")
    w("    parent: Thorax")
    w("    child: RibCage")
    for name, kind, parent, child, pl, cl, long_name in JOINTS:
        pa, ch = bodies[parent], bodies[child]
        gap = norm(sub(pa.to_global(pa.landmark(pl[0])), ch.to_global(ch.landmark(cl[0])))) * 1e3
        if kind == "spherical":
            w(f"  # {long_name}, ball and socket (3 dof). At the reference pose the Table 6 points")
            w(f"  # {parent}.{pl[0]} and {child}.{cl[0]} are {gap:.4f} mm apart.")
        else:
            gap2 = norm(sub(pa.to_global(pa.landmark(pl[1])), ch.to_global(ch.landmark(cl[1])))) * 1e3
            ax_a = mat_vec(pa.R, sub(pa.landmark(pl[1]), pa.landmark(pl[0])))
            ax_b = mat_vec(ch.R, sub(ch.landmark(cl[1]), ch.landmark(cl[0])))
            w(f"  # {long_name}, hinge (1 dof) about the axis {pl[0]}->{pl[1]} ({parent}) = {cl[0]}->{cl[1]} ({child}).")
            w(f"  # At the reference pose the Table 6 centres are {gap:.4f} mm apart, the axis points")
            w(f"  # {gap2:.4f} mm, and the two axis directions differ by {angle_deg(ax_a, ax_b):.5f} deg.")
        w(f"  - name: {name}")
        w(f"    type: {kind}")
        w(f"    parent: {parent}")
        w(f"    parent_point: {pl[0]}")
        if kind == "revolute":
            w(f"    parent_axis_point: {pl[1]}")
        w(f"    child: {child}")
        w(f"    child_point: {cl[0]}")
        if kind == "revolute":
            w(f"    child_axis_point: {cl[1]}")
    for name, parent, child, pp, cp, long_name in (LIGAMENTS if config.bonepin else []):
        pa, ch = bodies[parent], bodies[child]
        length = norm(sub(pa.to_global(pa.landmark(pp)), ch.to_global(ch.landmark(cp)))) * 1e3
        w(f"  # {long_name}: a taut, tension-only force element ({length:.1f} mm at the reference pose) whose")
        w("  # length follows the motion (length: free: no kinematic constraint, 9 degrees of freedom as in")
        w("  # the paper). Not in the paper's equations of motion; ESTIMATED attachments")
        w("  # (models/quental2012/README.md section 9). Without it nothing but the muscles holds the")
        w("  # clavicle's spin about SC -> AC.")
        w(f"  - name: {name}")
        w("    type: ligament")
        w(f"    parent: {parent}")
        w(f"    parent_point: {pp}")
        w(f"    child: {child}")
        w(f"    child_point: {cp}")
        w("    length: free")
    w("")

    w("contacts:")
    w("  # Scapulothoracic gliding plane: the scapula points TS_proj and AI_proj stay on the rib-cage")
    w("  # ellipsoid, axes = RibCage axes (Table 3).")
    if config.bonepin:
        w("  # The ellipsoid is FITTED to the scapula poses of the bone-pin means of Ludewig et al. 2009")
        w("  # (models/quental2012/README.md section 4.2):")
        w(f"  # {fit['count']} contact-point positions, RMS distance {fit['rms'] * 1e3:.2f} mm, largest {fit['max'] * 1e3:.2f} mm"
          f" ({', '.join(f'{k} {v * 1e3:.2f}' for k, v in fit['per_plane_max'].items())} mm);")
        w(f"  # the reference scapula is turned {fit['turn_deg']:.2f} deg about AC to sit on it (GH moves by"
          f" {norm(fit['gh_shift']) * 1e3:.2f} mm).")
    w("  # The paper's own ellipsoid" + (" (quental2012-paper)" if config.bonepin else "") +
      ": centre = rib-cage COM, semi-axes DERIVED (both printed contact")
    w("  # points on the surface, TS->TS_proj and AI->AI_proj along the normals; README section 4.1):")
    w(f"  # semi-axes {vec(semi_str)} m.")
    for proj, bony, phi, ang in checks:
        w(f"  # {proj}: {phi * 1e3:+.6f} mm off the surface; normal vs {bony}->{proj} direction: {ang:.4f} deg.")
    for proj, bony, ratios, dist in diag["single"]:
        w(f"  # {proj} alone gives 1/a^2 : 1/b^2 : 1/c^2 = {ratios[0]:.3f} : {ratios[1]:.3f} : 1"
          f" (|{bony} - {proj}| = {dist * 1e3:.2f} mm).")
    fit_ratios = [(semi[2] / semi[0]) ** 2, (semi[2] / semi[1]) ** 2]
    w(f"  # The fit: {fit_ratios[0]:.3f} : {fit_ratios[1]:.3f} : 1.")
    for proj, _ in CONTACT_POINTS:
        w(f"  - name: {proj}")
        w("    type: point_on_ellipsoid")
        w("    ellipsoid_body: RibCage")
        w("    ellipsoid:")
        if config.bonepin:
            w(f"      centre_m: {vec([f'{v:.7f}' for v in centre])}  # RibCage frame (fitted)")
            w(f"      semi_axes_m: {vec([f'{v:.7f}' for v in semi_fit])}  # a, b, c along RibCage x, y, z (fitted)")
        else:
            w("      centre_m: [0.0, 0.0, 0.0]  # rib-cage COM, RibCage frame")
            w(f"      semi_axes_m: {vec(semi_str)}  # a, b, c along RibCage x, y, z (derived)")
        w("      axes: {x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0]}  # the RibCage axes")
        w("    point_body: Scapula")
        w(f"    point: {proj}  # Table 6")
    w("")
    segments, params, straight, lengths, lengths_header = compute_muscles(bodies, bootstrap, config)
    out.extend(muscle_lines(bodies, segments, params, straight, lengths, lengths_header))
    return "\n".join(out) + "\n", semi_fit, checks, (segments, params)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configuration", choices=sorted(CONFIGURATIONS), default="bonepin",
                        help="bonepin (default: models/quental2012.yaml) or paper (models/quental2012-paper.yaml)")
    parser.add_argument("--check", action="store_true", help="exit 1 if the model file is not up to date")
    parser.add_argument("--stdout", action="store_true", help="print the model instead of writing it")
    parser.add_argument("--bootstrap", action="store_true",
                        help="write provisional muscle parameters (straight-line lengths) so that stage 2 "
                             "can compute the path lengths; see models/quental2012/README.md section 7")
    parser.add_argument("--report", action="store_true",
                        help="print the parameter table (Markdown) and exit")
    args = parser.parse_args()
    config = CONFIGURATIONS[args.configuration]
    output = config.output
    text, semi, checks, (segments, params) = generate(config, bootstrap=args.bootstrap)
    if args.report:
        sys.stdout.write(parameter_report(segments, params))
        return 0
    if args.stdout:
        sys.stdout.write(text)
        return 0
    if args.check:
        current = output.read_text() if output.exists() else ""
        if current != text:
            print(f"{output.relative_to(ROOT)} is out of date: run python3 {SCRIPT} --configuration "
                  f"{args.configuration}", file=sys.stderr)
            return 1
        print(f"{output.relative_to(ROOT)} is up to date")
        return 0
    output.write_text(text)
    print(f"wrote {output.relative_to(ROOT)}" + (" (PROVISIONAL muscle parameters: run stage 2)" if args.bootstrap else ""))
    adjusted = [p for p in params.values() if p.adjustments]
    print(f"37 segments; {len(adjusted)} adjusted by the 2 % rule" +
          (": " + ", ".join(f"{p.name} ({len(p.adjustments)})" for p in adjusted) if adjusted else ""))
    shifted = [p.name for p in params.values() if p.shift]
    print(f"{len(shifted)} with a tendon shift into {WORKING_RANGE[0]:g} <= l~ <= {WORKING_RANGE[1]:g}: " + ", ".join(shifted))
    print("rib-cage ellipsoid semi-axes a, b, c = " + ", ".join(f"{s:.7f}" for s in semi) + " m")
    return 0


if __name__ == "__main__":
    sys.exit(main())

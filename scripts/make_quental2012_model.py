#!/usr/bin/env python3
"""Generate models/quental2012.yaml, the skeleton of the Quental et al. (2012) upper-limb model.

Inputs (copies of the paper's tables, see models/quental2012/source/README.md):
    models/quental2012/source/bodies.csv     Tables 1, 2, 3: mass, principal inertia, COM, axes
    models/quental2012/source/landmarks.csv  Table 6: bony landmarks in the body frames

Output: models/quental2012.yaml (girdle model format, docs/model-format.md), with a comment
on every number saying which table it comes from. The only derived numbers are the
semi-axes of the rib-cage ellipsoid (see ellipsoid_semi_axes below and
models/quental2012/README.md); the joint gaps quoted in comments are computed here too.

Usage:
    python3 scripts/make_quental2012_model.py            # (re)write the model file
    python3 scripts/make_quental2012_model.py --check    # exit 1 if the file is out of date
    python3 scripts/make_quental2012_model.py --stdout   # print instead of writing

Standard-library Python 3 only.
"""

import argparse
import csv
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE_DIR = ROOT / "models" / "quental2012" / "source"
OUTPUT = ROOT / "models" / "quental2012.yaml"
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
    if name in LANDMARK_DESCRIPTIONS:
        return LANDMARK_DESCRIPTIONS[name] + " (Table 4)"
    return "Table 6"


def vec(strings):
    return "[" + ", ".join(strings) + "]"


def generate():
    bodies = read_tables()
    semi, diag = ellipsoid_semi_axes(bodies)
    semi_str = [f"{s:.7f}" for s in semi]
    semi_rounded = [float(s) for s in semi_str]
    checks = surface_check(semi_rounded, diag["points"])
    for proj, _, phi, ang in checks:
        if abs(phi) > 1e-6 or ang > 0.05:
            sys.exit(f"ellipsoid fit: {proj} is {phi * 1e3:.4f} mm off the surface, normal off by {ang:.4f} deg")

    out = []
    w = out.append
    w("# Quental et al. (2012) upper-limb model: the skeleton (bodies, joints, scapulothoracic contact).")
    w("#")
    w(f"# GENERATED by {SCRIPT} from models/quental2012/source/*.csv -- do not edit.")
    w(f"# Change the script or its sources and run: python3 {SCRIPT}")
    w("#")
    w("# Source: C. Quental, J. Folgado, J. Ambrosio, J. Monteiro (2012). A multibody biomechanical")
    w("# model of the upper limb including the shoulder girdle. Multibody Syst Dyn 28:83-108.")
    w("#   Table 1: masses and principal moments of inertia   Table 2: centres of mass (global)")
    w("#   Table 3: body axes (direction cosines, global)      Table 6: bony landmarks (body frames)")
    w("# Numbers are copied digit for digit as printed; the only derived numbers are the rib-cage")
    w("# ellipsoid's semi-axes. Derivation and assumptions: models/quental2012/README.md.")
    w("#")
    w("# Frames: global = thorax frame (ISB: X anterior, Y superior, Z right, origin at IJ).")
    w("# Each body frame has its origin at the body's COM (Table 2) and the Table 3 axes, which are")
    w("# the columns of R_GB: p_G = position_m + R_GB p_B. Units: m, kg, kg m^2.")
    w("# Body names have no spaces: the paper's 'Rib cage' is RibCage.")
    w("")
    w("format_version: 1")
    w("name: quental2012")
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
    w("")

    w("contacts:")
    w("  # Scapulothoracic gliding plane: the scapula points TS_proj and AI_proj stay on the rib-cage")
    w("  # ellipsoid. Centre = rib-cage COM (Table 2) = origin of the RibCage frame; axes = RibCage")
    w("  # axes (Table 3). The paper gives no semi-axes; they are DERIVED (models/quental2012/README.md):")
    w("  # both points exactly on the surface, and TS->TS_proj, AI->AI_proj as close as possible to")
    w("  # the surface normals (i.e. TS_proj, AI_proj taken as the normal projections of TS, AI).")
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
        w("      centre_m: [0.0, 0.0, 0.0]  # rib-cage COM, RibCage frame")
        w(f"      semi_axes_m: {vec(semi_str)}  # a, b, c along RibCage x, y, z (derived)")
        w("      axes: {x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0]}  # the RibCage axes")
        w("    point_body: Scapula")
        w(f"    point: {proj}  # Table 6")
    return "\n".join(out) + "\n", semi, checks


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the model file is not up to date")
    parser.add_argument("--stdout", action="store_true", help="print the model instead of writing it")
    args = parser.parse_args()
    text, semi, checks = generate()
    if args.stdout:
        sys.stdout.write(text)
        return 0
    if args.check:
        current = OUTPUT.read_text() if OUTPUT.exists() else ""
        if current != text:
            print(f"{OUTPUT.relative_to(ROOT)} is out of date: run python3 {SCRIPT}", file=sys.stderr)
            return 1
        print(f"{OUTPUT.relative_to(ROOT)} is up to date")
        return 0
    OUTPUT.write_text(text)
    print(f"wrote {OUTPUT.relative_to(ROOT)}")
    print("rib-cage ellipsoid semi-axes a, b, c = " + ", ".join(f"{s:.7f}" for s in semi) + " m")
    for proj, bony, phi, ang in checks:
        print(f"  {proj}: surface residual {phi * 1e3:+.6f} mm, normal vs {bony}->{proj}: {ang:.4f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())

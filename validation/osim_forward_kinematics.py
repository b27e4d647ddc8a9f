#!/usr/bin/env python3
"""Forward kinematics of an OpenSim 4.x model: every marker's ground position at every frame.

An evaluator independent of girdle's C++ import, written from the conventions recorded in
shared/reference/opensim-formats.md (OpenSim 4.0 layout, Simbody mobilizer definitions):

* Frames. Ground, the bodies, and PhysicalOffsetFrames (in a joint's <frames> or a body's
  <components>): X_parent_frame = (R = BodyXYZ(orientation), p = translation), where BodyXYZ(a, b, c)
  = Rx(a) Ry(b) Rz(c) maps frame coordinates to parent coordinates. A socket path is absolute
  (/ground, /bodyset/thorax, /bodyset/clavicle/cp_in_clavicle, /jointset/J/F) or `..` (the owner);
  a joint's socket_parent_frame / socket_child_frame name one of its own frames.
* Joints. X_G_child = X_G_P * X_P_C(q) * inverse(X_child_C), P and C the joint's parent and
  child frames.
  - CustomJoint: X_P_C = (R1 R2 R3, tau1 b1 + tau2 b2 + tau3 b3) with Ri the rotation by
    theta_i = f_i(q) about the unit axis a_i, each axis fixed in the frame produced by the
    rotations before it, and the translations along the unit axes b_i of P (not rotated).
    Functions: LinearFunction, Constant, MultiplierFunction, SimmSpline, PolynomialFunction.
  - PinJoint: Rz(q). WeldJoint: identity.
  - ScapulothoracicJoint (q1..q4 = abduction, elevation, upward rotation, winging):
    F = P turned by Rz(pi/2) (origin at P's), semi-axes along F's x, y, z (a, b, c) = (rY, rX, rZ)
    (the x and y radii swapped by that quarter turn); R_FM = Rx(q1) Ry(q2) Rz(q3),
    p_FM = diag(a, b, c) R_FM z; B1 = M turned back: R_F_B1 = R_FM Rz(-pi/2); winging pin about
    d = (-sin delta, cos delta, 0) through o = (ox, oy, 0) in B1; B2 = C.
* Coordinates. A coordinate is Rotational if it drives a rotation axis through a LinearFunction
  of slope +-1, Translational if it so drives a translation axis, Coupled otherwise (the
  coordinates of PinJoint and ScapulothoracicJoint are Rotational). Only Rotational columns of a
  table in degrees are converted to radians (thorax translations stay metres). A legacy
  (version 0) .mot is in degrees whatever inDegrees says. A coordinate the table lacks keeps its
  default value; a locked coordinate keeps its default value (OpenSim refuses to change it); a
  clamped one is pulled into its range.
* Markers: X_G_F(socket_parent_frame) * location.

Output: OpenSim's `_ik_model_marker_locations.sto` layout (legacy Storage: name line, version=1,
nRows, nColumns (time included), inDegrees=no, endheader, then `time` and NAME_tx NAME_ty NAME_tz
per marker, metres, tab-separated).

With --constraint-gaps the distances between the two points of every PointConstraint are
printed per frame summary (OpenSim IK enforces them to its assembly accuracy: a check that the
conventions here are OpenSim's). The `Conventions` flags turn single conventions off on purpose:
they exist to show that the check can tell (tests/opensim/test_osim_forward_kinematics.py).

Usage:
  python3 validation/osim_forward_kinematics.py MODEL.osim MOTION.mot --out markers.sto
          [--frames a:b:step] [--constraint-gaps]
Python 3 with numpy; the XML is read with the standard library (expat, for line numbers).
"""
import argparse
import dataclasses
import math
import pathlib
import sys
import xml.parsers.expat

try:
    import numpy as np
except ImportError:
    sys.exit(f"{sys.executable}: numpy is not installed (Debian: python3-numpy; run with /usr/bin/python3)")


class OsimError(Exception):
    """A problem with an input file: the message names the file and, where known, the line."""


# ----------------------------------------------------------------------------- XML with lines


class Element:
    __slots__ = ("tag", "attrib", "children", "text", "line")

    def __init__(self, tag, attrib, line):
        self.tag, self.attrib, self.children, self.text, self.line = tag, attrib, [], "", line

    def find(self, tag):
        for c in self.children:
            if c.tag == tag:
                return c
        return None

    def findall(self, tag):
        return [c for c in self.children if c.tag == tag]

    def findtext(self, tag, default=None):
        c = self.find(tag)
        return default if c is None else c.text.strip()

    def get(self, key, default=None):
        return self.attrib.get(key, default)


def parse_xml(path):
    """The document as Elements carrying their line numbers (comments dropped)."""
    parser = xml.parsers.expat.ParserCreate()
    root_holder, stack = [], []

    def start(tag, attrib):
        e = Element(tag, attrib, parser.CurrentLineNumber)
        if stack:
            stack[-1].children.append(e)
        else:
            root_holder.append(e)
        stack.append(e)

    def end(tag):
        stack.pop()

    def chars(data):
        if stack:
            stack[-1].text += data

    parser.StartElementHandler, parser.EndElementHandler, parser.CharacterDataHandler = start, end, chars
    try:
        with open(path, "rb") as f:
            parser.ParseFile(f)
    except OSError as e:
        raise OsimError(f"{path}: cannot read ({e.strerror})") from None
    except xml.parsers.expat.ExpatError as e:
        raise OsimError(f"{path} line {e.lineno}: not well-formed XML ({xml.parsers.expat.ErrorString(e.code)})") from None
    return root_holder[0]


# ----------------------------------------------------------------------------- rotations


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def body_xyz(a, b, c):
    """Body-fixed X-Y-Z: maps the rotated frame's coordinates to the parent's."""
    return rot_x(a) @ rot_y(b) @ rot_z(c)


def rot_axis(axis, angle):
    """Rotation by `angle` about the unit vector `axis` (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * kx + (1.0 - math.cos(angle)) * (kx @ kx)


class Transform:
    """X = (R, p): maps a point's coordinates in the child frame to the parent frame."""

    __slots__ = ("R", "p")

    def __init__(self, R=None, p=None):
        self.R = np.eye(3) if R is None else np.asarray(R, dtype=float)
        self.p = np.zeros(3) if p is None else np.asarray(p, dtype=float)

    def __matmul__(self, other):
        return Transform(self.R @ other.R, self.R @ other.p + self.p)

    def inverse(self):
        return Transform(self.R.T, -(self.R.T @ self.p))

    def apply(self, x):
        return self.R @ np.asarray(x, dtype=float) + self.p


# ----------------------------------------------------------------------------- functions


def simm_spline_coefficients(x, y):
    """SIMM's cubic spline (Forsythe, Malcolm & Moler's `spline`): the end conditions match
    the third derivative at each end to that of the cubic through the four end points (divided
    differences), not the natural spline's zero curvature; 2 points: a line; 3 points: the
    parabola through them. Returns b, c, d with y(t) = y_i + b_i h + c_i h^2 + d_i h^3 on
    [x_i, x_{i+1}], h = t - x_i."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    n = len(x)
    b, c, d = np.zeros(n), np.zeros(n), np.zeros(n)
    if n == 2:
        b[:] = (y[1] - y[0]) / (x[1] - x[0])
        return b, c, d
    nm1 = n - 1
    # Tridiagonal system for sigma_i = s''(x_i)/6 scaled: b diagonal, d off-diagonal, c rhs.
    d[0] = x[1] - x[0]
    c[1] = (y[1] - y[0]) / d[0]
    for i in range(1, nm1):
        d[i] = x[i + 1] - x[i]
        b[i] = 2.0 * (d[i - 1] + d[i])
        c[i + 1] = (y[i + 1] - y[i]) / d[i]
        c[i] = c[i + 1] - c[i]
    # End conditions: third derivatives from divided differences (zero for three points).
    b[0] = -d[0]
    b[nm1] = -d[n - 2]
    c[0] = 0.0
    c[nm1] = 0.0
    if n > 3:
        c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0])
        c[nm1] = c[n - 2] / (x[nm1] - x[n - 3]) - c[n - 3] / (x[n - 2] - x[n - 4])
        c[0] = c[0] * d[0] * d[0] / (x[3] - x[0])
        c[nm1] = -c[nm1] * d[n - 2] * d[n - 2] / (x[nm1] - x[n - 4])
    for i in range(1, n):  # forward elimination
        t = d[i - 1] / b[i - 1]
        b[i] -= t * d[i - 1]
        c[i] -= t * c[i - 1]
    c[nm1] /= b[nm1]  # back substitution
    for i in range(n - 2, -1, -1):
        c[i] = (c[i] - d[i] * c[i + 1]) / b[i]
    # Polynomial coefficients.
    b[nm1] = (y[nm1] - y[n - 2]) / d[n - 2] + d[n - 2] * (c[n - 2] + 2.0 * c[nm1])
    for i in range(nm1):
        b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i])
        d[i] = (c[i + 1] - c[i]) / d[i]
        c[i] = 3.0 * c[i]
    c[nm1] = 3.0 * c[nm1]
    d[nm1] = d[n - 2]
    return b, c, d


class SimmSpline:
    def __init__(self, x, y):
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.b, self.c, self.d = simm_spline_coefficients(self.x, self.y)

    def __call__(self, t):
        x, y = self.x, self.y
        if t < x[0]:  # linear beyond the ends, with the end slopes
            return y[0] + self.b[0] * (t - x[0])
        if t > x[-1]:
            return y[-1] + self.b[-1] * (t - x[-1])
        i = int(np.searchsorted(x, t, side="right")) - 1
        i = min(max(i, 0), len(x) - 2)
        h = t - x[i]
        return y[i] + h * (self.b[i] + h * (self.c[i] + h * self.d[i]))


def parse_numbers(text, where, count=None):
    try:
        v = [float(s) for s in text.split()]
    except ValueError:
        raise OsimError(f"{where}: '{text.strip()}' is not a list of numbers") from None
    if count is not None and len(v) != count:
        raise OsimError(f"{where}: expected {count} numbers, got {len(v)} ('{text.strip()}')")
    return v


FUNCTION_TAGS = ("LinearFunction", "Constant", "MultiplierFunction", "SimmSpline", "PolynomialFunction")


def function_element(parent, where):
    """The one function element of a TransformAxis (4.0: named by class; 3.x: inside <function>)."""
    for c in parent.children:
        if c.tag in FUNCTION_TAGS:
            return c
        if c.tag == "function":
            inner = [g for g in c.children]
            if len(inner) == 1:
                return inner[0]
    for c in parent.children:
        if c.tag not in ("coordinates", "axis") and c.tag.endswith(("Function", "Spline", "Constant")):
            raise OsimError(f"{where}, line {c.line}: function {c.tag} is not evaluated by this tool "
                            f"(it knows {', '.join(FUNCTION_TAGS)})")
    return None


def make_function(e, where):
    """A callable f(x) for a function element; also (kind, slope) for the motion-type rule."""
    w = f"{where}, {e.tag} (line {e.line})"
    if e.tag == "LinearFunction":
        slope, intercept = parse_numbers(e.findtext("coefficients", ""), w + ", coefficients", 2)
        return (lambda x: slope * x + intercept), ("linear", slope)
    if e.tag == "Constant":
        value = parse_numbers(e.findtext("value", ""), w + ", value", 1)[0]
        return (lambda x: value), ("constant", None)
    if e.tag == "MultiplierFunction":
        inner_holder = e.find("function")
        if inner_holder is None or len(inner_holder.children) != 1:
            raise OsimError(f"{w}: needs one function inside <function>")
        inner, _ = make_function(inner_holder.children[0], where)
        scale = parse_numbers(e.findtext("scale", "1"), w + ", scale", 1)[0]
        return (lambda x: scale * inner(x)), ("multiplier", None)
    if e.tag == "SimmSpline":
        xs = parse_numbers(e.findtext("x", ""), w + ", x")
        ys = parse_numbers(e.findtext("y", ""), w + ", y")
        if len(xs) != len(ys) or len(xs) < 2:
            raise OsimError(f"{w}: x and y need the same number (>= 2) of values, got {len(xs)} and {len(ys)}")
        if any(b <= a for a, b in zip(xs, xs[1:])):
            raise OsimError(f"{w}: the x values must increase")
        return SimmSpline(xs, ys), ("spline", None)
    if e.tag == "PolynomialFunction":
        coeffs = parse_numbers(e.findtext("coefficients", ""), w + ", coefficients")  # highest power first
        return (lambda x: float(np.polyval(coeffs, x))), ("polynomial", None)
    raise OsimError(f"{w}: function {e.tag} is not evaluated by this tool (it knows {', '.join(FUNCTION_TAGS)})")


# ----------------------------------------------------------------------------- model


@dataclasses.dataclass
class Conventions:
    """OpenSim's conventions as opensim-formats.md records them. Every flag is True for OpenSim;
    a False one is a deliberate error, used only to show that a check detects it."""
    ellipsoid_radii_swapped: bool = True     # (a, b, c) = (rY, rX, rZ) along F
    ellipsoid_frame_quarter_turn: bool = True  # R_TF = R_TP Rz(pi/2)
    mobilizer_quarter_turn: bool = True       # R_F_B1 = R_FM Rz(-pi/2)
    custom_axes_moving: bool = True           # CustomJoint rotation axes fixed in the rotated frames
    custom_translations_in_parent: bool = True  # CustomJoint translations along P's axes, unrotated


@dataclasses.dataclass
class Coordinate:
    name: str
    joint: str
    default: float
    range: tuple
    locked: bool
    clamped: bool
    motion_type: str = "Coupled"
    line: int = 0


class Frame:
    """A frame with its parent frame's path and the fixed transform to it (None for a body
    or ground, whose pose comes from its joint)."""

    def __init__(self, path, parent, X, line):
        self.path, self.parent, self.X, self.line = path, parent, X, line


class Joint:
    def __init__(self, kind, name, parent_frame, child_frame, coords, line):
        self.kind, self.name, self.parent_frame, self.child_frame = kind, name, parent_frame, child_frame
        self.coords, self.line = coords, line
        self.rot_axes, self.trans_axes = [], []  # CustomJoint: (unit axis, [coord names], f)
        self.radii = self.wing_origin = self.wing_direction = None

    def transform(self, q, conv):
        """X_P_C(q) for this joint; q maps coordinate names to values (rad or m)."""
        if self.kind == "WeldJoint":
            return Transform()
        if self.kind == "PinJoint":
            return Transform(rot_z(q[self.coords[0]]))
        if self.kind == "CustomJoint":
            R = np.eye(3)
            # Each rotation axis is fixed in the frame the previous rotations produced; the
            # deliberate error rotates every axis about P's axes instead (the fixed-axis order).
            for axis, names, f in self.rot_axes:
                theta = f(*[q[n] for n in names]) if names else f(0.0)
                R = R @ rot_axis(axis, theta) if conv.custom_axes_moving else rot_axis(axis, theta) @ R
            p = np.zeros(3)
            for axis, names, f in self.trans_axes:
                tau = f(*[q[n] for n in names]) if names else f(0.0)
                p = p + tau * axis
            if not conv.custom_translations_in_parent:
                p = R @ p
            return Transform(R, p)
        if self.kind == "ScapulothoracicJoint":
            q1, q2, q3, q4 = (q[n] for n in self.coords)
            rX, rY, rZ = self.radii
            abc = np.array([rY, rX, rZ]) if conv.ellipsoid_radii_swapped else np.array([rX, rY, rZ])
            X_P_F = Transform(rot_z(math.pi / 2) if conv.ellipsoid_frame_quarter_turn else np.eye(3))
            R_FM = body_xyz(q1, q2, q3)
            p_FM = abc * R_FM[:, 2]
            R_F_B1 = R_FM @ rot_z(-math.pi / 2) if conv.mobilizer_quarter_turn else R_FM
            X_F_B1 = Transform(R_F_B1, p_FM)
            delta = self.wing_direction
            d = np.array([-math.sin(delta), math.cos(delta), 0.0])
            o = np.array([self.wing_origin[0], self.wing_origin[1], 0.0])
            Rw = rot_axis(d, q4)
            X_B1_B2 = Transform(Rw, o - Rw @ o)
            return X_P_F @ X_F_B1 @ X_B1_B2
        raise AssertionError(self.kind)


JOINT_KINDS = ("CustomJoint", "PinJoint", "WeldJoint", "ScapulothoracicJoint")


class Model:
    def __init__(self, path):
        self.path = str(path)
        root = parse_xml(path)
        if root.tag != "OpenSimDocument":
            raise OsimError(f"{path} line {root.line}: the root element is <{root.tag}>, not <OpenSimDocument>")
        version = int(root.get("Version", "0"))
        if version < 30505:
            raise OsimError(f"{path}: Version {version}: this tool reads the OpenSim 4 layout (JointSet, "
                            "PhysicalOffsetFrames; Version >= 30505) only")
        m = root.find("Model")
        if m is None:
            raise OsimError(f"{path}: no <Model> element")
        self.name = m.get("name", "")
        self.frames = {}        # path -> Frame
        self.body_joint = {}    # body frame path -> Joint
        self.joints = []
        self.coordinates = {}   # name -> Coordinate
        self.markers = []       # (name, frame path, location)
        self.point_constraints = []  # (name, frame1, p1, frame2, p2, enforced)
        ground = m.find("Ground")
        self.frames["/ground"] = Frame("/ground", None, None, ground.line if ground is not None else 0)
        bodyset = self._objects(m, "BodySet")
        for b in bodyset:
            bpath = f"/bodyset/{b.get('name')}"
            self.frames[bpath] = Frame(bpath, None, None, b.line)
            comps = b.find("components")
            for f in (comps.children if comps is not None else []):
                if f.tag == "PhysicalOffsetFrame":
                    self._offset_frame(f, f"{bpath}/{f.get('name')}")
        for j in self._objects(m, "JointSet"):
            self._joint(j)
        for c in self._objects(m, "ConstraintSet"):
            where = f"{self.path} line {c.line}, {c.tag} {c.get('name')}"
            if c.tag != "PointConstraint":
                print(f"note: {where}: not a PointConstraint, not checked", file=sys.stderr)
                continue
            enforced = c.findtext("isEnforced", "true").lower() == "true"
            f1 = self._resolve(c.findtext("socket_body_1", ""), "/constraintset", where + ", socket_body_1")
            f2 = self._resolve(c.findtext("socket_body_2", ""), "/constraintset", where + ", socket_body_2")
            p1 = parse_numbers(c.findtext("location_body_1", ""), where + ", location_body_1", 3)
            p2 = parse_numbers(c.findtext("location_body_2", ""), where + ", location_body_2", 3)
            self.point_constraints.append((c.get("name"), f1, np.array(p1), f2, np.array(p2), enforced))
        for mk in self._objects(m, "MarkerSet"):
            where = f"{self.path} line {mk.line}, Marker {mk.get('name')}"
            fp = mk.findtext("socket_parent_frame")
            if fp is None:
                raise OsimError(f"{where}: no socket_parent_frame")
            frame = self._resolve(fp, "/markerset", where + ", socket_parent_frame")
            loc = parse_numbers(mk.findtext("location", ""), where + ", location", 3)
            self.markers.append((mk.get("name"), frame, np.array(loc)))
        for p in self.frames.values():
            if p.parent is None and p.path != "/ground" and p.path not in self.body_joint:
                raise OsimError(f"{self.path} line {p.line}: body {p.path} has no joint")
        self.order = self._joint_order()

    def _objects(self, m, set_tag):
        s = m.find(set_tag)
        if s is None:
            return []
        objs = s.find("objects")
        return objs.children if objs is not None else []

    def _resolve(self, socket, owner, where):
        """Absolute path of a socket; `..` (or a path starting with it) is relative to `owner`."""
        s = socket.strip()
        if not s:
            raise OsimError(f"{where}: empty socket")
        if not s.startswith("/"):
            parts = owner.rstrip("/").split("/")
            for piece in s.split("/"):
                if piece == "..":
                    parts.pop()
                elif piece not in ("", "."):
                    parts.append(piece)
            s = "/".join(parts) or "/"
        if s not in self.frames:
            raise OsimError(f"{where}: '{socket.strip()}' is not a frame of the model "
                            f"({', '.join(sorted(self.frames))})")
        return s

    def _offset_frame(self, f, path):
        where = f"{self.path} line {f.line}, PhysicalOffsetFrame {f.get('name')}"
        parent = f.findtext("socket_parent")
        if parent is None:
            raise OsimError(f"{where}: no socket_parent")
        # A socket path is relative to the component that owns the socket: the frame itself,
        # so `..` is the body (or joint) the frame belongs to.
        parent_path = self._resolve(parent, path, where + ", socket_parent")
        t = parse_numbers(f.findtext("translation", "0 0 0"), where + ", translation", 3)
        o = parse_numbers(f.findtext("orientation", "0 0 0"), where + ", orientation", 3)
        self.frames[path] = Frame(path, parent_path, Transform(body_xyz(*o), t), f.line)

    def _joint(self, j):
        where = f"{self.path} line {j.line}, {j.tag} {j.get('name')}"
        if j.tag not in JOINT_KINDS:
            raise OsimError(f"{where}: joint type {j.tag} is not evaluated by this tool "
                            f"(it knows {', '.join(JOINT_KINDS)})")
        jpath = f"/jointset/{j.get('name')}"
        frames = j.find("frames")
        for f in (frames.children if frames is not None else []):
            if f.tag == "PhysicalOffsetFrame":
                self._offset_frame(f, f"{jpath}/{f.get('name')}")

        def socket(tag):
            s = j.findtext(tag)
            if s is None:
                raise OsimError(f"{where}: no {tag}")
            own = f"{jpath}/{s}"
            return own if own in self.frames else self._resolve(s, jpath, f"{where}, {tag}")

        parent, child = socket("socket_parent_frame"), socket("socket_child_frame")
        coords = []
        cs = j.find("coordinates")
        for c in (cs.children if cs is not None else []):
            if c.tag != "Coordinate":
                continue
            cw = f"{self.path} line {c.line}, Coordinate {c.get('name')}"
            rng = parse_numbers(c.findtext("range", "-inf inf").replace("Inf", "inf"), cw + ", range", 2)
            coord = Coordinate(c.get("name"), j.get("name"),
                               parse_numbers(c.findtext("default_value", "0"), cw + ", default_value", 1)[0],
                               tuple(rng), c.findtext("locked", "false").lower() == "true",
                               c.findtext("clamped", "false").lower() == "true", line=c.line)
            self.coordinates[coord.name] = coord
            coords.append(coord.name)
        joint = Joint(j.tag, j.get("name"), parent, child, coords, j.line)
        if j.tag in ("PinJoint", "ScapulothoracicJoint"):
            expected = 1 if j.tag == "PinJoint" else 4
            if len(coords) != expected:
                raise OsimError(f"{where}: needs {expected} coordinates, has {len(coords)}")
            for n in coords:
                self.coordinates[n].motion_type = "Rotational"
        if j.tag == "ScapulothoracicJoint":
            joint.radii = parse_numbers(j.findtext("thoracic_ellipsoid_radii_x_y_z", ""),
                                        where + ", thoracic_ellipsoid_radii_x_y_z", 3)
            joint.wing_origin = parse_numbers(j.findtext("scapula_winging_axis_origin", "0 0"),
                                              where + ", scapula_winging_axis_origin", 2)
            joint.wing_direction = parse_numbers(j.findtext("scapula_winging_axis_direction", "0"),
                                                 where + ", scapula_winging_axis_direction", 1)[0]
        if j.tag == "WeldJoint" and coords:
            raise OsimError(f"{where}: a WeldJoint has no coordinates")
        if j.tag == "CustomJoint":
            st = j.find("SpatialTransform")
            if st is None:
                raise OsimError(f"{where}: no SpatialTransform")
            uses = {n: [] for n in coords}
            for name in ("rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"):
                ax = next((a for a in st.findall("TransformAxis") if a.get("name") == name), None)
                if ax is None:
                    raise OsimError(f"{where}: SpatialTransform has no TransformAxis '{name}'")
                aw = f"{where}, TransformAxis {name} (line {ax.line})"
                axis = np.array(parse_numbers(ax.findtext("axis", ""), aw + ", axis", 3))
                norm = np.linalg.norm(axis)
                if not norm > 0:
                    raise OsimError(f"{aw}: the axis is zero")
                names = ax.findtext("coordinates", "").split()
                for n in names:
                    if n not in uses:
                        raise OsimError(f"{aw}: coordinate '{n}' is not one of the joint's ({', '.join(coords)})")
                fe = function_element(ax, aw)
                if fe is None:
                    raise OsimError(f"{aw}: no function")
                f, kind = make_function(fe, aw)
                if len(names) > 1 and kind[0] != "constant":
                    raise OsimError(f"{aw}: a function of {len(names)} coordinates is not evaluated by this tool")
                for n in names:
                    uses[n].append((name.startswith("rotation"), kind))
                (joint.rot_axes if name.startswith("rotation") else joint.trans_axes).append((axis / norm, names, f))
            for n, u in uses.items():
                # CustomJoint.cpp's rule: one use, as a LinearFunction of slope +-1, on a rotation
                # axis: Rotational; on a translation axis: Translational; anything else: Coupled.
                if len(u) == 1 and u[0][1][0] == "linear" and abs(abs(u[0][1][1]) - 1.0) < 1e-12:
                    self.coordinates[n].motion_type = "Rotational" if u[0][0] else "Translational"
                else:
                    self.coordinates[n].motion_type = "Coupled"
        self.joints.append(joint)
        body = self._body_of(child)
        if body in self.body_joint:
            raise OsimError(f"{where}: body {body} already has joint {self.body_joint[body].name}")
        self.body_joint[body] = joint

    def _body_of(self, frame_path):
        f = self.frames[frame_path]
        while f.parent is not None:
            f = self.frames[f.parent]
        return f.path

    def _joint_order(self):
        order, done = [], {"/ground"}
        pending = list(self.joints)
        while pending:
            progressed = False
            for jt in list(pending):
                if self._body_of(jt.parent_frame) in done:
                    order.append(jt)
                    done.add(self._body_of(jt.child_frame))
                    pending.remove(jt)
                    progressed = True
            if not progressed:
                names = ", ".join(j.name for j in pending)
                raise OsimError(f"{self.path}: joints {names} do not connect to ground (a loop or a missing parent)")
        return order

    # -------------------------------------------------------------- evaluation

    def default_q(self):
        return {n: c.default for n, c in self.coordinates.items()}

    def body_poses(self, q, conv=Conventions()):
        """X_G_B of every body (and ground) for coordinate values q (rad, m)."""
        X = {"/ground": Transform()}

        def frame_in_body(path):
            f, T = self.frames[path], Transform()
            while f.parent is not None:
                T = f.X @ T
                f = self.frames[f.parent]
            return f.path, T

        for jt in self.order:
            pb, X_PB_P = frame_in_body(jt.parent_frame)
            cb, X_CB_C = frame_in_body(jt.child_frame)
            X[cb] = X[pb] @ X_PB_P @ jt.transform(q, conv) @ X_CB_C.inverse()
        return X

    def frame_pose(self, poses, path):
        f, T = self.frames[path], Transform()
        while f.parent is not None:
            T = f.X @ T
            f = self.frames[f.parent]
        return poses[f.path] @ T

    def point(self, poses, frame_path, location):
        return self.frame_pose(poses, frame_path).apply(location)

    def marker_positions(self, q, conv=Conventions()):
        poses = self.body_poses(q, conv)
        return np.array([self.point(poses, fp, loc) for _, fp, loc in self.markers])

    def constraint_gaps(self, q, conv=Conventions()):
        poses = self.body_poses(q, conv)
        return {name: float(np.linalg.norm(self.point(poses, f1, p1) - self.point(poses, f2, p2)))
                for name, f1, p1, f2, p2, enforced in self.point_constraints if enforced}


# ----------------------------------------------------------------------------- coordinates table


class MotionTable:
    """An OpenSim .mot/.sto of coordinates, converted to SI (rad, m) with the model's rules."""

    def __init__(self, path, model):
        self.path = str(path)
        try:
            lines = pathlib.Path(path).read_text().splitlines()
        except OSError as e:
            raise OsimError(f"{path}: cannot read ({e.strerror})") from None
        end = next((i for i, ln in enumerate(lines) if ln.strip().lower() == "endheader"), None)
        if end is None:
            raise OsimError(f"{path}: no 'endheader' line (not an OpenSim .mot/.sto table)")
        version, in_degrees = 0, None
        for ln in lines[:end]:
            s = ln.strip().strip('"')
            key, _, value = s.partition("=")
            if key.strip().lower() == "version" and value.strip():
                version = int(value.strip())
            if key.strip().lower() == "indegrees":
                in_degrees = value.strip().lower() in ("yes", "y", "true")
        if version == 0 and self.path.lower().endswith(".mot"):
            in_degrees = True  # OpenSim's rule for a legacy .mot, applied after the header is read
        self.in_degrees = bool(in_degrees)
        li = end + 1
        while li < len(lines) and not lines[li].strip():
            li += 1
        if li >= len(lines):
            raise OsimError(f"{path}: no column labels after 'endheader'")
        labels = lines[li].split("\t") if version >= 2 else lines[li].split()
        labels = [lb.strip() for lb in labels]
        if labels[0].lower() != "time":
            raise OsimError(f"{path} line {li + 1}: the first column must be 'time' (got '{labels[0]}')")
        rows = []
        for k in range(li + 1, len(lines)):
            if not lines[k].strip():
                continue
            tok = lines[k].split()
            if len(tok) != len(labels):
                raise OsimError(f"{path} line {k + 1}: {len(tok)} values for {len(labels)} columns")
            try:
                rows.append([float(t) for t in tok])
            except ValueError:
                raise OsimError(f"{path} line {k + 1}: a value is not a number") from None
        if not rows:
            raise OsimError(f"{path}: no data rows")
        data = np.array(rows)
        self.time = data[:, 0]
        self.q = {}
        self.missing = []
        self.notes = []
        for name, c in model.coordinates.items():
            col = self._column(labels, name, c.joint)
            if col is None:
                self.missing.append(name)
                continue
            v = data[:, col].copy()
            if self.in_degrees and c.motion_type == "Rotational":
                v = np.radians(v)
            if c.locked:
                if np.any(np.abs(v - c.default) > 1e-12):
                    self.notes.append(f"{path}: coordinate '{name}' is locked: kept at its default {c.default:g}, "
                                      "not the file's values")
                v = np.full_like(v, c.default)
            elif c.clamped:
                v = np.clip(v, c.range[0], c.range[1])
            self.q[name] = v
        for name in self.missing:
            self.notes.append(f"{path}: no column for coordinate '{name}': kept at its default "
                              f"{model.coordinates[name].default:g}")
            self.q[name] = np.full(len(self.time), model.coordinates[name].default)
        known = set(model.coordinates)
        self.unused = [lb for lb in labels[1:] if self._name_of(lb) not in known]

    @staticmethod
    def _name_of(label):
        parts = [p for p in label.split("/") if p]
        if len(parts) >= 2 and parts[-1] == "value":
            return parts[-2]
        return parts[-1] if parts else label

    def _column(self, labels, name, joint):
        for k, lb in enumerate(labels):
            if lb == name or lb == f"/jointset/{joint}/{name}/value" or (
                    lb.endswith("/value") and self._name_of(lb) == name):
                return k
        return None

    def frame(self, k):
        return {n: float(v[k]) for n, v in self.q.items()}


# ----------------------------------------------------------------------------- output


def write_marker_locations(path, names, time, xyz, title="Model Marker Locations (osim_forward_kinematics.py)"):
    """OpenSim's _ik_model_marker_locations.sto layout; xyz: frames x markers x 3 (m)."""
    labels = ["time"] + [f"{n}_{a}" for n in names for a in ("tx", "ty", "tz")]
    out = [title, "version=1", f"nRows={len(time)}", f"nColumns={len(labels)}", "inDegrees=no", "endheader",
           "\t".join(labels)]
    for k, t in enumerate(time):
        out.append("\t".join([f"{t:.8f}"] + [f"{v:.12g}" for v in xyz[k].ravel()]))
    tmp = pathlib.Path(str(path) + ".partial")
    tmp.write_text("\n".join(out) + "\n")
    tmp.replace(path)


def parse_frames(spec, n):
    """'a:b:step' (Python slice of the rows; any part may be empty)."""
    parts = spec.split(":")
    if len(parts) > 3:
        raise OsimError(f"--frames '{spec}': expected a:b:step")
    try:
        vals = [int(p) if p.strip() else None for p in parts] + [None] * (3 - len(parts))
    except ValueError:
        raise OsimError(f"--frames '{spec}': expected integers a:b:step") from None
    if vals[2] == 0:
        raise OsimError(f"--frames '{spec}': the step must not be 0")
    return list(range(n))[slice(*vals)]


def evaluate(model, motion, frames, conv=Conventions()):
    xyz = np.array([model.marker_positions(motion.frame(k), conv) for k in frames])
    return xyz


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model")
    ap.add_argument("motion")
    ap.add_argument("--out", required=True, help="marker locations .sto (OpenSim's _ik_model_marker_locations layout)")
    ap.add_argument("--frames", default="::", help="rows a:b:step of the motion (Python slice), default all")
    ap.add_argument("--constraint-gaps", action="store_true",
                    help="print the gap of every enforced PointConstraint (median, max over the frames)")
    a = ap.parse_args(argv)
    try:
        model = Model(a.model)
        motion = MotionTable(a.motion, model)
        frames = parse_frames(a.frames, len(motion.time))
        if not frames:
            raise OsimError(f"--frames '{a.frames}': selects no frame of {len(motion.time)}")
        for note in motion.notes:
            print("note:", note, file=sys.stderr)
        xyz = evaluate(model, motion, frames)
        write_marker_locations(a.out, [m[0] for m in model.markers], motion.time[frames], xyz)
        print(f"{a.out}: {len(model.markers)} markers, {len(frames)} frames")
        if a.constraint_gaps:
            gaps = [model.constraint_gaps(motion.frame(k)) for k in frames]
            for name in (gaps[0] if gaps else {}):
                g = np.array([x[name] for x in gaps])
                print(f"PointConstraint {name}: gap median {np.median(g):.3e} m, max {g.max():.3e} m "
                      f"over {len(g)} frames")
    except OsimError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

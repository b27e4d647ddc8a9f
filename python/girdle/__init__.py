"""girdle: muscle forces, activations and joint reactions of the shoulder and arm.

    import girdle
    model = girdle.load_model("quental2012")          # a built-in name or a model file
    motion = girdle.abduction(model, end_deg=90)      # or girdle.read_motion("abd.sto", model)
    res = girdle.solve(model, motion, objective="energy")
    res.forces[:, res.segment_names.index("DLTa")]    # N, one value per frame
    motion.isb_angles[:, girdle.ISB_ANGLE_NAMES.index("isb_st_x")]   # ISB angles, rad (F, 15)

`solve` takes the options of `girdle solve`; the Results it returns hold numpy arrays, name
lists and the summary dict of summary.json, and pickle, so a study can farm solves out to a
process pool (concurrent.futures.ProcessPoolExecutor or multiprocessing). Never solve from
several threads: Ipopt with Debian's sequential MUMPS is not thread-safe; the module holds
the GIL during a solve so that threads are safe but serial.

Model variants (docs/variants.md): solve("quental2012", variant={"rsa": "grammont"}) or
variant_model(name, {...}); a bad key raises VariantError naming it.

Errors raise exceptions with the CLI's messages, all girdle.Error (a ValueError): ModelError (a
bad model file names the element, field and line), MotionError, StorageError,
SharingProblemError, VariantError; ValueError for a bad option.
"""

import json
import sys

from girdle import _build_info

__version__ = _build_info.VERSION


def _wrong_interpreter(problem):
    """ImportError naming this interpreter and the one girdle was built for (the README's
    `python3` is often a pyenv or venv Python without Debian's numpy)."""
    return ImportError(f"girdle: {problem} under {sys.executable} (Python {sys.version_info[0]}.{sys.version_info[1]}); "
                       f"girdle was built for {_build_info.PYTHON} (Python {_build_info.PYTHON_VERSION}, with Debian's "
                       f"python3-numpy): run {_build_info.PYTHON} instead")


# numpy is imported by the compiled part only when a solve returns arrays; without this check
# `import girdle` succeeds and the first solve fails with "No module named numpy".
try:
    import numpy  # noqa: F401
except ImportError as e:
    raise _wrong_interpreter("numpy cannot be imported") from e
try:
    from girdle._core import (Error, Model, ModelError, Motion, MotionError, SharingProblemError, StorageError, VariantError,
                              builtin_models, load_model)
    from girdle import _core
except ImportError as e:
    raise _wrong_interpreter(f"the compiled module cannot be loaded ({e})") from e

__all__ = ["__version__", "Error", "Model", "Motion", "Results", "ModelError", "MotionError", "StorageError", "SharingProblemError",
           "VariantError", "builtin_models", "load_model", "read_motion", "opensim_motion", "abduction", "variant_model",
           "isb_angles", "solve", "ANGLE_NAMES", "ISB_ANGLE_NAMES"]

# Columns of Motion.angles: the DSEM joint angles (rad; docs/motions.md §1).
ANGLE_NAMES = tuple(Motion.angle_names)
# Columns of Motion.isb_angles and isb_angles(): the ISB angles (rad; docs/motions.md, ISB angles):
# SC, AC, ST Y-X-Z (isb_sc_y, isb_sc_x, isb_sc_z, ...), HT, GH Y-X-Y (isb_ht_y1, isb_ht_x, isb_ht_y2, ...).
ISB_ANGLE_NAMES = tuple(_core.isb_angle_names)


def isb_angles(model, motion, scapula_frame="AC"):
    """The ISB joint angles (Wu et al. 2005) of a motion's poses: an (F, 15) array in rad, columns
    ISB_ANGLE_NAMES. scapula_frame "AC" (Ludewig et al. 2009's frame, the default) or "AA" (the
    ISB's; the model needs a Scapula landmark AA, else MotionError)."""
    if isinstance(model, str):
        model = load_model(model)
    return _core.isb_angles(model, motion, str(scapula_frame))


def _with_isb_angles(motion, model):
    """Attaches isb_angles ((F, 15), rad, or None for a model without the shoulder's bodies and
    landmarks) and isb_angle_names to a motion."""
    try:
        motion.isb_angles = _core.isb_angles(model, motion, "AC")
    except MotionError:
        motion.isb_angles = None
    motion.isb_angle_names = list(ISB_ANGLE_NAMES)
    return motion


def read_motion(path, model):
    """A motion file (written by `girdle motion ...`, or any table with the pose columns) as a
    Motion of model; its angles (DSEM, (F, 11)) and isb_angles ((F, 15)) are those of its poses."""
    return _with_isb_angles(_core.read_motion(path, model), model)

# Last axis of Results.reactions_N and Results.reactions_BW.
REACTION_COMPONENTS = ("fx", "fy", "fz", "mx", "my", "mz")


def abduction(model, start_deg=13.0, end_deg=109.0, duration_s=7.0, rate_hz=20.0, plane="coronal",
              hand_mass_kg=0.0, rhythm_scale=1.0, rhythm="ludewig2009"):
    """The built-in abduction (minimum-jerk humeral elevation) with a shoulder rhythm.

    plane: "coronal", "scapular" or "flexion"; hand_mass_kg: a point mass at the hand;
    rhythm: "ludewig2009" (bone-pin means of Ludewig et al. 2009, absolute ISB angles) or
    "degroot2001" (the de Groot & Brand regression, as changes from the reference pose);
    rhythm_scale: the clavicle's and scapula's change from the reference elevation x k (0: no
    girdle motion; docs/variants.md). The defaults are `girdle motion abduction`'s:
    13° to 109° in 7 s at 20 Hz, ludewig2009.
    """
    return _with_isb_angles(_core.abduction(model, float(start_deg), float(end_deg), float(duration_s), float(rate_hz),
                                            plane, float(hand_mass_kg), float(rhythm_scale), str(rhythm)), model)


class Results:
    """One solve. Arrays are indexed by frame first.

    time            (F,)          s
    activations     (F, m)        segment activations
    forces          (F, m)        tendon force a C + P (N); forces_active (a C), forces_passive (P)
    reserves        (F, r)        reserve moments (N m), names in reserve_names
    reactions_N     (F, J, 6)     wrench of joint j on its child body, global axes:
                                  force (N) and moment about the joint point (N m), REACTION_COMPONENTS
    reactions_BW    (F, J, 3)     the force components in % body weight
    reactions_body_frame (F, J, 6) the same wrenches in the axes of each joint's child body
    muscle_lengths  (F, m)        musculotendon path length (m); muscle_velocities (m/s, lengthening +)
    muscle_work_J   (m, 3)        positive, negative and net work of each segment over the motion (J)
    summary         dict          the keys of summary.json (status, objective, peaks, ...)
    failed_frames   list of frame indices not within tolerance (or without a usable Ipopt point)
    acceptable_frames list of frame indices within tolerance at Ipopt's acceptable level only
    frame_status    list (F,)     solver status of each frame ("optimal", ...)
    frame_max_residual (F,)       largest equation residual per frame (N or N m)
    frame_max_reserve  (F,)       largest |reserve| per frame
    frame_within_tolerance (F,)   residuals, rows and bounds within tolerance
    frame_diagnostics dict        for each failed frame: largest_residuals [(coordinate, value)],
                                  muscles_at_lower/upper, violated_inequalities, violated_coupling,
                                  active_reserves, from_fallback
    solves          list of dict  one per Ipopt solve: status, ipopt_message, iterations, seconds, ...

    to_dataframe(table) gives one of the tables (TABLES) as a pandas DataFrame indexed by time.
    """

    # The per-frame tables and how their columns are named: per segment, per reserve, or per
    # joint and component (as the CLI's CSV columns, e.g. GH_fx).
    TABLES = {"activations": "segments", "forces": "segments", "forces_active": "segments",
              "forces_passive": "segments", "muscle_lengths": "segments", "muscle_velocities": "segments",
              "reserves": "reserves", "reactions_N": "joints", "reactions_BW": "joints",
              "reactions_body_frame": "joints"}

    def __init__(self, raw):
        summary_json = raw.pop("summary_json")
        self.__dict__.update(raw)
        self.summary = json.loads(summary_json)

    @property
    def success(self):
        return self.summary["success"]

    @property
    def status(self):
        return self.summary["status"]

    @staticmethod
    def _index(names, name, what):
        """Position of `name` in `names`; KeyError listing the valid names otherwise."""
        try:
            return list(names).index(name)
        except ValueError:
            raise KeyError(f"no {what} named {name!r}; the {what}s are: {', '.join(names)}") from None

    def segment(self, name):
        """Column of segment `name` in the (F, m) arrays (KeyError listing the segments if none)."""
        return self._index(self.segment_names, name, "segment")

    def joint(self, name):
        """Index of joint `name` in the reaction arrays (KeyError listing the joints if none)."""
        return self._index(self.joint_names, name, "joint")

    def to_dataframe(self, table):
        """The per-frame table `table` (one of TABLES, e.g. "forces" or "reactions_N") as a pandas
        DataFrame indexed by time, columns named as in the CLI's CSV files. pandas is optional:
        ImportError if it is not installed; the numpy arrays need nothing."""
        if table not in self.TABLES:
            raise KeyError(f"no table named {table!r}; the tables are: {', '.join(self.TABLES)}")
        try:
            import pandas
        except ImportError as e:
            raise ImportError(f"Results.to_dataframe needs pandas, which {sys.executable} cannot import "
                              f"(Debian: apt-get install python3-pandas); Results.{table} is the same data as a "
                              "numpy array") from e
        values = getattr(self, table)
        kind = self.TABLES[table]
        if kind == "joints":
            components = REACTION_COMPONENTS[:values.shape[2]]
            columns = [f"{j}_{c}" for j in self.joint_names for c in components]
            values = values.reshape(values.shape[0], -1)
        else:
            columns = list(self.segment_names if kind == "segments" else self.reserve_names)
        return pandas.DataFrame(values, index=pandas.Index(self.time, name="time"), columns=columns)

    def joint_force_BW(self, name):
        """|reaction force| of joint `name` per frame, % body weight."""
        import numpy as np
        return np.linalg.norm(self.reactions_BW[:, self.joint(name), :], axis=1)

    # Plain attributes only, so the default pickling (by __dict__) round-trips exactly.
    def __getstate__(self):
        return self.__dict__.copy()

    def __setstate__(self, state):
        self.__dict__.update(state)

    def __repr__(self):
        return (f"<girdle.Results {self.status}: {len(self.time)} frames, {len(self.segment_names)} segments, "
                f"objective {self.summary['objective']:.6g}>")


def opensim_motion(osim_path, coordinates, lowpass_hz=None, time_range=None):
    """An OpenSim coordinates file (.mot or .sto, e.g. the inverse-kinematics result) as a Motion
    of the OpenSim model osim_path, prepared as OpenSim's tools do (padded, resampled, low-pass
    filtered at lowpass_hz if given); time_range = (first, last) in s limits it."""
    first, last = time_range if time_range is not None else (None, None)
    motion = _core.opensim_motion(osim_path, coordinates, -1.0 if lowpass_hz is None else float(lowpass_hz),
                                  first, last)
    motion.isb_angles = None  # an OpenSim model has not the Quental bodies and landmarks
    motion.isb_angle_names = list(ISB_ANGLE_NAMES)
    return motion


def variant_model(model, variant, body_mass_kg=_core.default_body_mass_kg):
    """The model edited by a variant (docs/variants.md): a dict KEY -> value, e.g.
    {"rsa": "grammont", "rsa.medialise_mm": 25, "weaken.SUPR": 0}; lists give comma-separated
    values ({"remove": ["SUPR", "INFR"]}). model: a built-in name or a model file (the variant
    edits the model's file). Returns (Model, info dict); info["summary"] is summary.json's
    "variant" entry. Bad keys or values raise VariantError naming the key."""
    if not isinstance(model, str):
        raise TypeError("a variant edits the model's file: pass the model as a built-in name or a file path")
    pairs = []
    for key, value in dict(variant).items():
        if isinstance(value, (list, tuple)):
            value = ",".join(str(v) for v in value)
        pairs.append((str(key), str(value)))
    raw = _core.variant_model(model, pairs, float(body_mass_kg))
    info = {k: raw[k] for k in ("body_mass_kg", "removed_segments", "hand_load_kg", "rhythm_scale",
                                "has_rhythm_scale", "reverse")}
    info["summary"] = json.loads(raw["summary_json"])
    return raw["model"], info


def solve(model, motion="abduction", *, mode="global", objective="energy", coupling=True, stability=True,
          gh_stability=True, st_compression=True, reserves=True, reserve_weight=_core.default_reserve_weight,
          refine_reserves=True, passive=True, body_mass_kg=None, disabled_segments=(), variant=None, linear_solver="auto", rhythm="",
          time_range=None, lowpass_hz=None, glenoid_version_deg=_core.default_glenoid_version_deg,
          glenoid_inclination_deg=_core.default_glenoid_inclination_deg, out=None, report=True):
    """Muscle-force sharing along a motion, as `girdle solve` (the same library steps, so the
    same policy and numbers).

    model: a Model, or a built-in name or model file; motion: a Motion, a built-in motion
    ("abduction", the default, or "shrug") or a motion file. mode: "global" (one NLP) or
    "per-frame"; objective: a name `girdle solve --help` lists (optim/objective_kind.hpp);
    coupling: activation dynamics between frames; stability: GH stability and ST compression
    (gh_stability and st_compression each alone); reserves and reserve_weight (J per (N m)^2);
    refine_reserves: where the weighted solve stops at Ipopt's acceptable level with reserves in
    use, solve again lexicographically (reserves least, then the muscles; summary
    ["reserve_refinement"] says what happened; False keeps the weighted solve);
    passive: the passive muscle force; body_mass_kg for % body weight (default 77.5 kg for a
    girdle model);
    disabled_segments: segments that carry no force, as if removed (e.g. ["SUPR"]).
    variant: a dict of variant keys (docs/variants.md), as `girdle solve --set KEY=VALUE`; the
    model must then be a built-in name or a file, and a given Motion object takes the hand load
    but not rhythm_scale (which only the built-in abduction has). rhythm: the built-in
    abduction's shoulder rhythm ("ludewig2009" or "degroot2001"); time_range = (first, last) in
    s; glenoid_version_deg and glenoid_inclination_deg: the glenoid frame. linear_solver:
    Ipopt's KKT solver, "auto" (girdle's band solver where it applies, else MUMPS), "schur" or
    "mumps"; summary["linear_solver"] names the one used.

    out: a folder to write the result files to, exactly as `girdle solve --out` writes them
    (report: with report.html and view.json). Frames whose pose is not assembled are left out
    and listed in summary["frames_left_out"].

    An OpenSim model (a .osim path) is solved as OpenSim's static optimisation, as `girdle
    solve` does: motion is its coordinates file (lowpass_hz, time_range as OpenSim's tools) or a
    Motion from opensim_motion, and coupling, stability, reserves and the passive force are off
    (objective="activation2" is OpenSim's default cost).
    """
    assignments = []
    if variant:
        if not isinstance(model, str):
            raise TypeError("a variant edits the model's file: pass the model as a built-in name or a file path")
        for key, value in dict(variant).items():
            if isinstance(value, (list, tuple)):
                value = ",".join(str(v) for v in value)
            assignments.append(f"{key}={value}")
    if isinstance(disabled_segments, str):
        disabled_segments = [disabled_segments]
    raw = _core.solve(model, motion, mode, objective, bool(coupling), bool(stability), bool(gh_stability),
                      bool(st_compression), bool(reserves), float(reserve_weight),
                      bool(refine_reserves), bool(passive),
                      None if body_mass_kg is None else float(body_mass_kg), list(disabled_segments), assignments,
                      str(linear_solver), str(rhythm), None if time_range is None else tuple(map(float, time_range)),
                      None if lowpass_hz is None else float(lowpass_hz), float(glenoid_version_deg),
                      float(glenoid_inclination_deg), None if out is None else str(out), bool(report))
    return Results(raw)

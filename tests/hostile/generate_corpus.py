#!/usr/bin/env python3
"""Writes the hostile-input corpus of tests/data/hostile/ (issue 18): damaged copies of one
valid file of each kind girdle reads, and manifest.tsv saying how each is run and what girdle
must do with it. Run again after changing a seed; the files are committed so that the suite
does not depend on this script. Large inputs (10 MB lines, expansion bombs that grow when read)
are made at test time by run_corpus.py, not stored.

Usage: python3 tests/hostile/generate_corpus.py [ROOT]   (ROOT: the project, default ../..)
"""
import pathlib
import shutil
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
OUT = ROOT / "tests" / "data" / "hostile"

# Each kind: the seed text, the file extension, and the command ({file}, {tmp}: a scratch folder
# that must not be left behind; {result}: a solve's result folder the runner makes).
TINY_MODEL = """format_version: 1
name: tiny
gravity: [0.0, -9.80665, 0.0]
bodies:
  - name: Arm
    mass_kg: 1.5
    inertia: {principal: [0.01, 0.01, 0.002]}
    position_m: [0, -0.2, 0]
    axes:
      x: [1, 0, 0]
      y: [0, 1, 0]
      z: [0, 0, 1]
    landmarks:
      top: [0, 0.2, 0]
      bottom: [0, -0.2, 0]
joints:
  - name: shoulder
    type: spherical
    parent: ground
    parent_point: [0, 0, 0]
    child: Arm
    child_point: top
"""


def emg_seed():
    rows = ["time,DLTa,DLT m"]
    for k in range(200):
        t = k * 0.01
        a = 0.02 + (0.5 if 0.8 <= t <= 1.4 else 0.0) * (1 + ((k * 37) % 11) / 10)
        b = 0.03 + (0.4 if 1.0 <= t <= 1.8 else 0.0) * (1 + ((k * 53) % 7) / 7)
        rows.append(f"{t:.2f},{a:.4f},{b:.4f}")
    return "\n".join(rows) + "\n"


def trc_seed():
    lines = (ROOT / "tests/data/orthoload-s8r/transformed_MSffkg1.trc").read_text().splitlines()
    head = lines[:5]
    head[2] = head[2].replace("\t566\t", "\t20\t", 1).replace("\t566", "\t20")
    return "\n".join(head + lines[5:25]) + "\n"


def marker_csv_seed(trc):
    lines = trc.splitlines()
    names = [n for n in lines[3].split("\t")[2:] if n]
    header = ["time"] + [f"{n}_{a}" for n in names for a in "xyz"]
    rows = [",".join(header)]
    for l in lines[5:]:
        cells = l.split("\t")
        rows.append(",".join(cells[1:2 + 3 * len(names)]))
    return "\n".join(rows) + "\n"


def setup_seed():
    s = (ROOT / "tests/data/opensim-arm26/arm26_Setup_StaticOptimization.xml").read_text()
    return (s.replace("<model_file> arm26.osim </model_file>", "<model_file> ../../opensim-arm26/arm26.osim </model_file>")
             .replace("arm26_InverseKinematics.mot", "../../opensim-arm26/arm26_InverseKinematics.mot"))


def study_seed():
    s = (ROOT / "examples/studies/seed002_population.yaml").read_text()
    return s.replace("count: 1000", "count: 3")


def motion_seed():
    # A girdle motion file of the Quental model: 6 frames of the built-in abduction, written by
    # `girdle motion abduction --duration 1 --rate 5` (stored in tests/data/hostile/seeds/).
    return (OUT / "seeds" / "abduction_6frames.sto").read_text()


def mot_seed():
    lines = (ROOT / "tests/data/opensim-arm26/arm26_InverseKinematics.mot").read_text().splitlines()
    end = next(i for i, l in enumerate(lines) if l.strip().lower() == "endheader")
    head = [l.replace("nRows=", "nRows=").strip() for l in lines[:end + 2]]
    body = lines[end + 2:end + 22]
    head = [("nRows=20" if l.startswith("nRows=") else l) for l in head]
    return "\n".join(head + body) + "\n"


def load_seed():
    return (ROOT / "tests/data/orthoload-s8r/S8R_200809_1_39_MSffkg1_tx_first40.txt").read_text()


# Damage that applies to any text: (name, function of the text).
def truncations(t):
    return [(f"truncated_{p}pct", t[: len(t) * p // 100]) for p in (5, 33, 66, 95)]


def generic(t):
    out = truncations(t)
    out += [("empty", ""), ("whitespace_only", "   \n\t\n"), ("binary", bytes(range(256)).decode("latin-1") * 4),
            ("nul_in_middle", t[: len(t) // 2] + "\0" + t[len(t) // 2:]), ("utf16", t.encode("utf-16").decode("latin-1")),
            ("crlf", t.replace("\n", "\r\n")), ("bom", "\ufeff" + t), ("no_final_newline", t.rstrip("\n")),
            ("doubled", t + t), ("last_line_cut", t.rstrip("\n").rsplit("\n", 1)[0] + "\n" + t.rstrip("\n").rsplit("\n", 1)[1].strip()[:3] + "\n")]
    return out


def replace_nth_number(t, n, new):
    """t with the n-th number-looking token (counted from the data part) replaced."""
    import re
    matches = list(re.finditer(r"(?<![\w.])-?\d+\.\d+(?:[eE][-+]?\d+)?", t))
    if not matches:
        return t
    m = matches[min(n, len(matches) - 1)]
    return t[: m.start()] + new + t[m.end():]


def numbers(t, tag="v"):
    out = []
    for k, new in (("nan", "nan"), ("inf", "inf"), ("minus_inf", "-inf"), ("huge", "1e308"), ("overflow", "1e999"),
                   ("tiny", "1e-320"), ("word", "abc"), ("hex", "0x1p3"), ("comma_decimal", "1,5"), ("empty_cell", "")):
        for pos in (3, 40):
            out.append((f"{tag}{pos}_{k}", replace_nth_number(t, pos, new)))
    return out


def lines_of(t):
    return t.splitlines()


def table(t, data_start):
    """Damage to a table with header lines before `data_start` (0-based) and data rows after."""
    ls = lines_of(t)
    head, rows = ls[:data_start], ls[data_start:]
    j = lambda rs: "\n".join(head + rs) + "\n"
    sep = "\t" if "\t" in rows[0] else ","
    first_col = lambda r, v: sep.join([v] + r.split(sep)[1:])
    out = [
        ("header_only", "\n".join(head) + "\n"),
        ("one_row", j(rows[:1])),
        ("two_rows", j(rows[:2])),
        ("row_short", j(rows[:3] + [sep.join(rows[3].split(sep)[:-2])] + rows[4:])),
        ("row_long", j(rows[:3] + [rows[3] + sep + "1" + sep + "2"] + rows[4:])),
        ("row_blank", j(rows[:3] + [""] + rows[3:])),
        ("time_repeated", j(rows[:4] + [rows[3]] + rows[4:])),
        ("time_backwards", j(rows[:3] + [rows[4], rows[3]] + rows[5:])),
        ("time_nan", j(rows[:3] + [first_col(rows[3], "nan")] + rows[4:])),
        ("time_word", j(rows[:3] + [first_col(rows[3], "t")] + rows[4:])),
        ("time_huge", j(rows[:3] + [first_col(rows[3], "1e300")] + rows[4:])),
        ("all_rows_nan", j([first_col(r, r.split(sep)[0]).split(sep)[0] + sep + sep.join("nan" for _ in r.split(sep)[1:]) for r in rows])),
        ("reversed_rows", j(rows[::-1])),
        ("header_cut", "\n".join(head[:max(0, data_start - 1)] + rows) + "\n"),
    ]
    return out


def model_damage(t):
    ls = lines_of(t)
    j = lambda x: "\n".join(x) + "\n"
    rep = lambda a, b: t.replace(a, b, 1)
    deep = "bodies: " + "[" * 20000 + "]" * 20000 + "\n"
    bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}]\n"
        for i in range(9)) + t
    return [
        ("mass_negative", rep("mass_kg: 1.5", "mass_kg: -1.5")), ("mass_word", rep("mass_kg: 1.5", "mass_kg: heavy")),
        ("mass_nan", rep("mass_kg: 1.5", "mass_kg: .nan")), ("mass_inf", rep("mass_kg: 1.5", "mass_kg: .inf")),
        ("mass_huge", rep("mass_kg: 1.5", "mass_kg: 1e308")), ("mass_list", rep("mass_kg: 1.5", "mass_kg: [1.5]")),
        ("inertia_negative", rep("[0.01, 0.01, 0.002]", "[-0.01, 0.01, 0.002]")),
        ("inertia_triangle", rep("[0.01, 0.01, 0.002]", "[0.01, 0.001, 0.1]")),
        ("inertia_short", rep("[0.01, 0.01, 0.002]", "[0.01, 0.01]")),
        ("position_nan", rep("position_m: [0, -0.2, 0]", "position_m: [0, .nan, 0]")),
        ("position_string", rep("position_m: [0, -0.2, 0]", "position_m: here")),
        ("axes_not_orthogonal", rep("y: [0, 1, 0]", "y: [1, 1, 0]")), ("axes_zero", rep("x: [1, 0, 0]", "x: [0, 0, 0]")),
        ("axes_left_handed", rep("z: [0, 0, 1]", "z: [0, 0, -1]")),
        ("duplicate_body", t.replace("joints:", "  - name: Arm\n    mass_kg: 1\n    inertia: {principal: [1, 1, 1]}\n    position_m: [0, 0, 0]\n    axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}\njoints:")),
        ("duplicate_landmark", rep("      bottom: [0, -0.2, 0]", "      bottom: [0, -0.2, 0]\n      bottom: [0, -0.3, 0]")),
        ("joint_unknown_type", rep("type: spherical", "type: telescopic")),
        ("joint_missing_child", rep("child: Arm", "child: Leg")), ("joint_missing_point", rep("child_point: top", "child_point: middle")),
        ("joint_self", rep("parent: ground", "parent: Arm")),
        ("joint_cycle", t + "  - name: again\n    type: spherical\n    parent: Arm\n    parent_point: bottom\n    child: Arm\n    child_point: top\n"),
        ("no_joints", t.split("joints:")[0]), ("no_bodies", "format_version: 1\nname: tiny\nbodies: []\n"),
        ("format_version_9", rep("format_version: 1", "format_version: 9")), ("no_name", rep("name: tiny\n", "")),
        ("bodies_map", rep("bodies:\n  - name: Arm", "bodies:\n  Arm:")), ("tab_indent", t.replace("    mass_kg", "\tmass_kg")),
        ("unclosed_flow", rep("[0.01, 0.01, 0.002]", "[0.01, 0.01, 0.002")), ("unknown_key", rep("mass_kg: 1.5", "mass_kg: 1.5\n    colour: red")),
        ("deep_nesting", deep), ("alias_bomb", bomb), ("scalar_document", "42\n"), ("sequence_document", "- a\n- b\n"),
        ("gravity_nan", rep("[0.0, -9.80665, 0.0]", "[0.0, .nan, 0.0]")), ("gravity_short", rep("[0.0, -9.80665, 0.0]", "[0.0]")),
        ("muscle_unknown_body", t + "muscles:\n  - name: M\n    max_isometric_force_N: 100\n    optimal_fibre_length_m: 0.1\n    tendon_slack_length_m: 0.1\n    path:\n      - {type: origin, body: Nowhere, point: [0, 0, 0]}\n      - {type: insertion, body: Arm, point: bottom}\n"),
        ("muscle_negative_force", t + "muscles:\n  - name: M\n    max_isometric_force_N: -100\n    optimal_fibre_length_m: 0.1\n    tendon_slack_length_m: 0.1\n    path:\n      - {type: origin, body: ground, point: [0, 0.1, 0]}\n      - {type: insertion, body: Arm, point: bottom}\n"),
        ("muscle_one_point", t + "muscles:\n  - name: M\n    max_isometric_force_N: 100\n    optimal_fibre_length_m: 0.1\n    tendon_slack_length_m: 0.1\n    path:\n      - {type: origin, body: ground, point: [0, 0.1, 0]}\n"),
    ]


def osim_damage(t):
    rep = lambda a, b: t.replace(a, b, 1)
    bomb = ('<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol">' + "".join(
        f'<!ENTITY lol{i} "{("&lol" + (str(i - 1) if i > 1 else "") + ";") * 10}">' for i in range(1, 10)) + ']>\n<OpenSimDocument Version="40000"><Model name="&lol9;"/></OpenSimDocument>\n')
    xxe = '<?xml version="1.0"?>\n<!DOCTYPE m [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n<OpenSimDocument Version="40000"><Model name="&x;"/></OpenSimDocument>\n'
    return [
        ("no_bodyset", t.replace("<BodySet", "<NoBodySet").replace("</BodySet>", "</NoBodySet>")),
        ("mass_word", rep("<mass>", "<mass>heavy ")), ("mass_nan", rep("<mass>", "<mass>nan ")),
        ("unclosed_tag", t.replace("</Model>", "")), ("wrong_root", t.replace("OpenSimDocument", "SimDocument")),
        ("entity_bomb", bomb), ("external_entity", xxe), ("not_xml", "this is not xml\n"),
        ("joint_unknown_parent", rep("<socket_parent_frame>", "<socket_parent_frame>nowhere_")),
        ("muscle_unknown_body", rep("<socket_parent_frame>", "<socket_parent_frame>")),
    ]


def setup_damage(t):
    rep = lambda a, b: t.replace(a, b, 1)
    return [
        ("model_missing", rep("../../opensim-arm26/arm26.osim", "no_such_model.osim")),
        ("coordinates_missing", rep("../../opensim-arm26/arm26_InverseKinematics.mot", "no_such_motion.mot")),
        ("initial_time_word", rep("<initial_time>", "<initial_time>soon ")), ("final_before_initial", rep("<final_time>", "<final_time>-5 ")),
        ("cutoff_negative", rep("<lowpass_cutoff_frequency_for_coordinates>", "<lowpass_cutoff_frequency_for_coordinates>-3 ")),
        ("unclosed", t[: len(t) // 2]), ("not_opensim", "<root><a/></root>\n"),
        ("entity_bomb", osim_damage("")[5][1]),
    ]


def study_damage(t):
    rep = lambda a, b: t.replace(a, b, 1)
    return [
        ("count_zero", rep("count: 3", "count: 0")), ("count_negative", rep("count: 3", "count: -3")),
        ("count_huge", rep("count: 3", "count: 100000000000")), ("count_word", rep("count: 3", "count: many")),
        ("range_reversed", rep("uniform: [1.4, 2.0]", "uniform: [2.0, 1.4]")), ("range_nan", rep("uniform: [1.4, 2.0]", "uniform: [.nan, 2.0]")),
        ("unknown_input", rep("height_m:", "heigth_m:")), ("unknown_method", rep("latin-hypercube", "monte-carlo-ish")),
        ("unknown_output", rep("forces.DLTa", "forces.DLTz")), ("unknown_model", rep("model: quental2012", "model: quental2099")),
        ("unknown_motion", rep("motion: abduction", "motion: cartwheel")), ("timeout_negative", rep("timeout_s: 300", "timeout_s: -1")),
        ("no_inputs", t.split("inputs:")[0]), ("ahi_out_of_range", rep("ahi_mm: {uniform: [0, 25]}", "ahi_mm: {uniform: [0, 2500]}")),
        ("seed_word", rep("seed: 2", "seed: two")),
    ]


def main():
    seeds = OUT / "seeds"
    if not (seeds / "abduction_6frames.sto").exists():
        sys.exit(f"missing {seeds}/abduction_6frames.sto: write it with "
                 "`girdle motion abduction --duration 1 --rate 5 --out` first")
    for d in OUT.iterdir():
        if d.is_dir() and d.name != "seeds":
            shutil.rmtree(d)
    trc = trc_seed()
    kinds = [
        # kind, ext, seed, command, damage functions (each returns (name, text) pairs)
        ("model", "yaml", TINY_MODEL, "model check {file}", [generic, model_damage, lambda t: numbers(t, "n")]),
        ("osim", "osim", (ROOT / "tests/data/opensim-arm26/arm26.osim").read_text(), "model check {file}",
         [lambda t: truncations(t) + [("empty", ""), ("binary", bytes(range(256)).decode("latin-1"))], osim_damage]),
        ("motion", "sto", motion_seed(), "motion check {file}",
         [generic, lambda t: table(t, t.splitlines().index("endheader") + 2), lambda t: numbers(t, "n")]),
        ("mot", "mot", mot_seed(), "solve --model tests/data/opensim-arm26/arm26.osim --motion {file} --out {tmp}/out",
         [generic, lambda t: table(t, next(i for i, l in enumerate(t.splitlines()) if l.lower() == "endheader") + 2), lambda t: numbers(t, "n")]),
        ("trc", "trc", trc, "motion markers {file} --out {tmp}/m.sto",
         [generic, lambda t: table(t, 5), lambda t: numbers(t, "n")]),
        ("markers_csv", "csv", marker_csv_seed(trc), "motion markers {file} --csv-units mm --out {tmp}/m.sto",
         [generic, lambda t: table(t, 1), lambda t: numbers(t, "n")]),
        ("emg", "csv", emg_seed(), "emg onoff {file} --out {tmp}/emg", [generic, lambda t: table(t, 1), lambda t: numbers(t, "n")]),
        ("setup", "xml", setup_seed(), "solve --opensim-setup {file} --out {tmp}/out", [lambda t: truncations(t), setup_damage]),
        ("study", "yaml", study_seed(), "study plan {file} --out {tmp}/run", [lambda t: truncations(t)[:2] + [("empty", "")], study_damage]),
        ("load", "txt", load_seed(), "compare loads {result} {file} --out {tmp}/cmp",
         [lambda t: truncations(t) + [("empty", ""), ("binary", bytes(range(256)).decode("latin-1"))], lambda t: numbers(t, "n")]),
    ]
    manifest = ["file\tcommand"]
    count = 0
    for kind, ext, seed, command, damages in kinds:
        d = OUT / kind
        d.mkdir(parents=True)
        (d / f"valid.{ext}").write_text(seed, encoding="latin-1" if kind == "binary" else "utf-8")
        manifest.append(f"{kind}/valid.{ext}\t{command}")
        for damage in damages:
            for name, text in damage(seed):
                path = d / f"{name}.{ext}"
                if path.exists():
                    continue
                path.write_bytes(text.encode("utf-8", "surrogateescape") if isinstance(text, str) else text)
                manifest.append(f"{kind}/{name}.{ext}\t{command}")
                count += 1
    (OUT / "manifest.tsv").write_text("\n".join(manifest) + "\n")
    print(f"wrote {count} damaged files and {len(kinds)} valid seeds under {OUT}")


if __name__ == "__main__":
    main()

# Model variants from Python (docs/variants.md): solve(variant={...}) agrees with
# `girdle solve --set`, errors name the key, and the model must be given by name or file.
import json
import os
import subprocess

import numpy as np
import pytest

import girdle


def test_variant_model_edits_and_errors(model):
    m, info = girdle.variant_model("quental2012", {"rsa": "grammont", "remove": ["SUPR", "INFR"]})
    assert m.segment_names == model.segment_names
    assert info["removed_segments"] == ["SUPR", "INFR"]
    assert info["summary"]["rsa"]["cone_half_angle_deg"] == pytest.approx(48.19, abs=0.01)
    with pytest.raises(girdle.VariantError, match="variant key 'height_m': must be in"):
        girdle.variant_model("quental2012", {"height_m": 180})
    with pytest.raises(girdle.VariantError, match="variant key 'rhythm_scael': unknown key"):
        girdle.variant_model("quental2012", {"rhythm_scael": 0.5})
    with pytest.raises(TypeError, match="built-in name or a file path"):
        girdle.solve(model, variant={"rsa": "grammont"})


def test_solve_with_variant_matches_the_cli(tmp_path):
    variant = {"rsa": "grammont", "hand_load_kg": 1.0, "rhythm_scale": 0.8}
    res = girdle.solve("quental2012", variant=variant)
    assert res.success
    cmd = [os.environ["GIRDLE_CLI"], "solve", "--out", str(tmp_path), "--json", "--no-report", "--quiet"]
    for k, v in variant.items():
        cmd += ["--set", f"{k}={v}"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    cli = json.loads(out.stdout)
    assert res.summary["peak_reaction_BW"]["GH"] == pytest.approx(cli["peak_reaction_BW"]["GH"], rel=1e-9)
    assert res.summary["objective"] == pytest.approx(cli["objective"], rel=1e-9)

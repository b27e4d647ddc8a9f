# Without coupling the all-frames problem separates by frame: global and per-frame solves
# must reach the same optimum.
import numpy as np

import girdle


def test_per_frame_equals_global_without_coupling(model):
    motion = girdle.abduction(model, start_deg=30, end_deg=90, duration_s=1.0, rate_hz=10)
    g = girdle.solve(model, motion, mode="global", coupling=False)
    p = girdle.solve(model, motion, mode="per-frame", coupling=False)
    assert g.success and p.success
    assert g.summary["mode"] == "global" and p.summary["mode"] == "per-frame"
    np.testing.assert_allclose(p.activations, g.activations, atol=1e-5)
    np.testing.assert_allclose(p.forces, g.forces, rtol=1e-4, atol=1e-2)
    np.testing.assert_allclose(p.reactions_N, g.reactions_N, rtol=1e-4, atol=1e-2)
    assert abs(p.summary["objective"] - g.summary["objective"]) <= 1e-6 * abs(g.summary["objective"])

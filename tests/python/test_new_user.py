# What a new user of the module meets first (issue 19): the interpreter without numpy, the
# version, tables as DataFrames, and names that do not exist.
import os
import subprocess
import sys
import types

import pytest

import girdle


def test_import_without_numpy_names_the_interpreter_to_use():
    # numpy made unimportable in a child interpreter, as on a Python without Debian's numpy.
    code = "import sys; sys.modules['numpy'] = None; import girdle"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: girdle: numpy cannot be imported under " + sys.executable), last
    assert "run " + girdle._build_info.PYTHON + " instead" in last, last


def test_version_is_the_project_version():
    assert isinstance(girdle.__version__, str) and girdle.__version__.count(".") == 2, girdle.__version__
    assert "__version__" in girdle.__all__


@pytest.fixture(scope="module")
def results():
    model = girdle.load_model("quental2012")
    return girdle.solve(model, girdle.abduction(model, end_deg=40, duration_s=2.0, rate_hz=5.0))


def test_unknown_segment_joint_or_table_is_a_key_error_listing_the_names(results):
    with pytest.raises(KeyError, match="no segment named 'DLTx'; the segments are: .*DLTc, DLTa"):
        results.segment("DLTx")
    with pytest.raises(KeyError, match="no joint named 'gh'; the joints are: .*GH"):
        results.joint("gh")
    with pytest.raises(KeyError, match="no table named 'force'; the tables are: activations, forces"):
        results.to_dataframe("force")
    assert results.segment("DLTa") == results.segment_names.index("DLTa")


class _FakeFrame:
    """Stands in for pandas.DataFrame: records what to_dataframe passes."""

    def __init__(self, values, index, columns):
        self.values, self.index, self.columns = values, index, columns


def _fake_pandas():
    pandas = types.ModuleType("pandas")
    pandas.DataFrame = _FakeFrame
    pandas.Index = lambda values, name: (name, list(values))
    return pandas


def test_to_dataframe_columns_as_the_cli_names_them(results, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", _fake_pandas())
    f = results.to_dataframe("forces")
    assert f.columns == results.segment_names and f.values.shape == results.forces.shape
    assert f.index == ("time", list(results.time))
    r = results.to_dataframe("reactions_N")
    gh = results.joint("GH")
    assert r.columns[6 * gh:6 * gh + 6] == ["GH_fx", "GH_fy", "GH_fz", "GH_mx", "GH_my", "GH_mz"]
    assert (r.values[:, 6 * gh + 2] == results.reactions_N[:, gh, 2]).all()
    bw = results.to_dataframe("reactions_BW")
    assert bw.columns[3 * gh:3 * gh + 3] == ["GH_fx", "GH_fy", "GH_fz"]


def test_to_dataframe_without_pandas_says_so(results, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    with pytest.raises(ImportError, match="Results.to_dataframe needs pandas"):
        results.to_dataframe("activations")

# Shared fixtures: the default abduction solved once per test process (a global solve of
# 141 frames takes a while on a loaded machine), and the paths ctest passes in.
import os
import pathlib

import pytest

import girdle


@pytest.fixture(scope="session")
def cli():
    return os.environ["GIRDLE_CLI"]


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(os.environ["GIRDLE_SOURCE_DIR"])


@pytest.fixture(scope="session")
def model():
    return girdle.load_model("quental2012")


@pytest.fixture(scope="session")
def default_results(model):
    return girdle.solve(model, girdle.abduction(model))

"""Shared fixtures of the Python module's tests (run by ctest: python.test_*)."""
import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("LESPLAN_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture
def source():
    return SOURCE


@pytest.fixture
def cli():
    path = os.environ.get("LESPLAN_CLI")
    if not path:
        pytest.skip("LESPLAN_CLI (the lesplan command) is not set")
    return path


@pytest.fixture
def plugin():
    path = os.environ.get("LESPLAN_PATH_BIAS_PLUGIN")
    if not path:
        pytest.skip("LESPLAN_PATH_BIAS_PLUGIN (the example plugin, examples/sampler_plugin) is not set")
    return path

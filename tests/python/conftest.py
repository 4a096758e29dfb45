# pytest set-up for the Python module's tests (ctest python:*, tests/CMakeLists.txt): the module is
# imported from the build tree, KANEGEN_BUILD_DIR/python, never from an installed copy, and the CLI
# of the same build (KANEGEN_BUILD_DIR/runtime/kanegen) is the reference the tests compare with.
import os
import sys

import pytest

BUILD_DIR = os.environ.get("KANEGEN_BUILD_DIR")
SOURCE_DIR = os.environ.get("KANEGEN_SOURCE_DIR") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
if not BUILD_DIR:
    raise RuntimeError("set KANEGEN_BUILD_DIR to the kanegen build (ctest does)")
sys.path.insert(0, os.path.join(BUILD_DIR, "python"))

import kanegen  # noqa: E402  (a failure here is a collection error: the run fails, it is not skipped)

if not os.path.dirname(kanegen.__file__).startswith(os.path.join(BUILD_DIR, "python")):
    raise RuntimeError(f"imported kanegen from {kanegen.__file__}, not from the build {BUILD_DIR}")


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: compiles a project (kanegen.build()); ctest label slow")


@pytest.fixture(scope="session")
def cli():
    return os.path.join(BUILD_DIR, "runtime", "kanegen")


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def build_dir():
    return BUILD_DIR

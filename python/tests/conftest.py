import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def naobox_binary():
    """The C++ tool: $NAOBOX_BINARY (set by ctest), else <root>/build/naobox."""
    path = os.environ.get("NAOBOX_BINARY") or str(ROOT / "build" / "naobox")
    if not os.access(path, os.X_OK):
        path = shutil.which("naobox")
    if not path:
        pytest.skip("the naobox binary is not built")
    return path


def pytest_configure(config):
    # Debian 12's dask.distributed on its tornado: not ours to fix.
    config.addinivalue_line("filterwarnings", "ignore:make_current is deprecated:DeprecationWarning")


def shortened(path, duration_s):
    """A bundled scenario's YAML with its duration cut to duration_s, without the
    actions at or after the new end."""
    import yaml
    doc = yaml.safe_load(pathlib.Path(path).read_text())
    doc["duration_s"] = duration_s
    doc["actions"] = [a for a in doc.get("actions", []) if a["at_s"] < duration_s]
    return yaml.safe_dump(doc, sort_keys=False)

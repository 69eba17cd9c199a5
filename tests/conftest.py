"""Fixtures shared by the ROS 2 and bag test suites."""

import json
import os
from pathlib import Path

import pytest


@pytest.fixture
def jazzy_type_hash():
    """The RIHS01 hash Jazzy's rosidl wrote for a type (`pkg/msg/Type`, `pkg/srv/Type`): from
    the installed share/<pkg>/<kind>/<Type>.json (the wheels, or this package's interfaces)."""

    def lookup(type_name):
        pkg, kind, name = type_name.split("/")
        for prefix in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
            f = Path(prefix) / "share" / pkg / kind / f"{name}.json"
            if f.exists():
                return json.loads(f.read_text())["type_hashes"][0]["hash_string"]
        raise AssertionError(f"no type description of {type_name} installed")

    return lookup

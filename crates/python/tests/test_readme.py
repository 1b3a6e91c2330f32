"""The README's Python example runs as written."""

import re

from conftest import ROOT


def test_readme_python_example_runs():
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Python"):]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks, "no python example in the README's Python section"
    namespace = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)
    assert namespace["state"].frame == 100
    assert namespace["speed"][0] > 10.0


def test_readme_tactics2d_example_runs():
    """The three lines of "Inside tactics2d", in a fresh interpreter with tactics2d installed."""
    import os
    import subprocess
    import sys

    import pytest

    pytest.importorskip("tactics2d")
    text = (ROOT / "README.md").read_text()
    section = text[text.index("### Inside tactics2d"):]
    block = re.findall(r"```python\n(.*?)```", section, re.S)[0]
    assert len(block.strip().splitlines()) == 3
    check = "\nassert type(env.scenario_manager.agent.physics_model).__module__ == 'kinetics2d'\n"
    env = dict(os.environ, SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy", PYTHONWARNINGS="ignore")
    subprocess.run([sys.executable, "-c", block + check], check=True, env=env, capture_output=True)

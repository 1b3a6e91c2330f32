"""Typing: the stubs (``kinetics2d/_kinetics2d.pyi``) match the extension module (mypy's
``stubtest``), the package passes ``mypy --strict``, and so does the README's Python example;
a wrong call fails it. ``help()`` and ``repr()`` say what a model and a state are. The mypy
checks skip without mypy (the Python CI venv installs it)."""

import re

import pytest

import kinetics2d as k
from conftest import ROOT, four_models


@pytest.fixture(scope="module")
def mypy_strict(tmp_path_factory):
    """``mypy --strict`` on the given arguments: ``(exit status, output)``; one cache for the
    module's runs (numpy's stubs are read once)."""
    api = pytest.importorskip("mypy.api")
    cache = tmp_path_factory.mktemp("mypy_cache")

    def run(*args):
        stdout, stderr, status = api.run(["--strict", "--cache-dir", str(cache), "--no-error-summary", *args])
        return status, stdout + stderr

    return run


def readme_example():
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Python"):]
    return re.findall(r"```python\n(.*?)```", section, re.S)[0]


def test_stubs_match_the_extension_module():
    stubtest = pytest.importorskip("mypy.stubtest")
    assert stubtest.test_stubs(stubtest.parse_options(["kinetics2d._kinetics2d"])) == 0


def test_package_passes_mypy_strict(mypy_strict):
    status, out = mypy_strict("-p", "kinetics2d")
    assert status == 0, out


def test_readme_python_example_passes_mypy_strict(mypy_strict, tmp_path):
    example = tmp_path / "readme_example.py"
    example.write_text(readme_example())
    status, out = mypy_strict(str(example))
    assert status == 0, out
    # The stubs have teeth: a string for a number, and our State's field read as a string.
    wrong = tmp_path / "wrong.py"
    wrong.write_text(readme_example() + '\nmodel.step(state, "fast", 0.1)\nlabel: str = state.frame\n')
    status, out = mypy_strict(str(wrong))
    assert status == 1 and out.count("error:") == 2, out


@pytest.mark.parametrize("model", four_models())
def test_model_repr_names_every_constructor_parameter(model):
    import inspect

    text = repr(model)
    assert text.startswith(type(model).__name__ + "(") and "interval=100" in text
    for name in inspect.signature(type(model)).parameters:
        assert f"{name}=" in text, name
    if "tire=" not in text:  # the drift model abbreviates its 32 tire coefficients
        assert repr(eval(text, vars(k))) == text  # a constructor call: the same model again


def test_help_names_parameters_units_and_ranges():
    import pydoc

    text = pydoc.render_doc(k.SingleTrackKinematics, renderer=pydoc.plaintext)
    assert "SingleTrackKinematics(lf, lr, mu=None, steer_range=None" in text
    assert "m/s" in text and "rad" in text and "(min, max)" in text
    state_text = pydoc.render_doc(k.State, renderer=pydoc.plaintext)
    assert "Yaw rate, rad/s" in state_text and "Time stamp, ms" in state_text
    assert "yaw_rate=0.25" in repr(k.State(0, speed=1.0, yaw_rate=0.25))

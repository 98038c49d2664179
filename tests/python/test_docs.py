# SPDX-License-Identifier: MIT
"""The tour of docs/python.md runs: every ```python block, in order, in one namespace, from the source tree."""
import contextlib
import io
import os
import re


def test_the_tour_of_docs_python_md_runs(source_dir):
    text = (source_dir / "docs" / "python.md").read_text(encoding="utf-8")
    blocks = re.findall(r"^```python\n(.*?)^```$", text, re.M | re.S)
    assert len(blocks) >= 5
    namespace = {}
    cwd = os.getcwd()
    os.chdir(source_dir)
    try:
        for k, code in enumerate(blocks):
            with contextlib.redirect_stdout(io.StringIO()) as out:
                exec(compile(code, f"docs/python.md block {k + 1}", "exec"), namespace)
            assert out.getvalue(), f"block {k + 1} printed nothing"
    finally:
        os.chdir(cwd)
    assert namespace["error"].field == "friction.phi"


def _described(obj):
    """The doc without pybind11's signature lines ("name(args) -> type")."""
    doc = obj.__doc__ or ""
    lines = [line for line in doc.splitlines() if line.strip() and not re.match(r"^\d*\.?\s*\w+\(.*\)( -> .*)?$", line)]
    return " ".join(lines).strip()


def test_every_public_function_and_class_has_a_docstring():
    import inspect

    import gouge

    missing = []
    for module in (gouge, gouge.friction, gouge.slider, gouge.analysis, gouge.dem, gouge.params):
        assert _described(module), module.__name__
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if (inspect.isclass(obj) or callable(obj)) and not inspect.ismodule(obj) and not _described(obj):
                missing.append(f"{module.__name__}.{name}")
    assert not missing, missing

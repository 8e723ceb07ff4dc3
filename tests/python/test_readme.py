"""The README's API example runs as written and says what it claims."""

import pathlib
import re

import numpy as np
import pytest

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_example_runs_and_gives_the_stated_epsilon():
    text = README.read_text()
    block = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    scope = {}
    exec(compile(block, "README.md", "exec"), scope)
    assert scope["report"].closed and scope["report"].outward
    assert len(scope["cands"]) > 0 and set(scope["cands"].classes) <= {"axis", "plane_rim"}
    assert len(scope["hand"].dof_names) == 8
    res = scope["res"]
    assert res.poses.shape == (len(res), 4, 4) and np.any(res.force_closure)
    # Six face-centre contacts of a cube, tangents along the axes: mu sqrt(2/3) (facts file).
    assert scope["q"].epsilon == pytest.approx(0.5 * (2 / 3) ** 0.5, abs=1e-6)
    assert scope["q"].force_closure

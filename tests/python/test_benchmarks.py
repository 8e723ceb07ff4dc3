"""Every benchmark program still runs: each in its --quick mode (tiny inputs, seconds), so a
renamed function or a moved module breaks CI instead of a published figure."""

import os
import pathlib
import subprocess
import sys

import pytest

BENCHMARKS = pathlib.Path(__file__).resolve().parents[2] / "benchmarks"
PROGRAMS = sorted(BENCHMARKS.glob("bench_*.py"))


def test_every_benchmark_has_a_quick_mode():
    assert len(PROGRAMS) >= 10
    missing = [p.name for p in PROGRAMS if '"--quick"' not in p.read_text()]
    assert not missing, f"benchmarks without --quick: {missing}"


@pytest.mark.parametrize("program", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_benchmark_runs_in_quick_mode(program, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("PYTHONPATH", None)  # the installed package, as a user runs them
    r = subprocess.run([sys.executable, str(program), "--quick"], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, f"{program.name} --quick exited {r.returncode}:\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    # a benchmark reports figures: at least one table row or number on its output
    assert any(ch.isdigit() for ch in r.stdout), r.stdout[-2000:]

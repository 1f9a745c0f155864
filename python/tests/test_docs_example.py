"""The worked example of docs/python.md runs as written (when matplotlib is installed; the
project does not depend on it) and gives the numbers the page states."""
import re

import pytest

from conftest import SOURCE


def test_the_worked_example_runs(tmp_path, monkeypatch):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    page = (SOURCE / "docs" / "python.md").read_text()
    code = re.search(r"## A worked example.*?```python\n(.*?)```", page, re.S).group(1)
    figure = tmp_path / "upper_pivots.png"
    assert 'fig.savefig("upper_pivots.png"' in code
    code = code.replace('fig.savefig("upper_pivots.png"', f'fig.savefig({str(figure)!r}')
    monkeypatch.chdir(SOURCE)
    scope = {}
    exec(compile(code, "docs/python.md", "exec"), scope)
    import matplotlib.pyplot as plt

    plt.close("all")
    assert figure.stat().st_size > 10000
    rc, gain = scope["rc"], scope["gain"]
    assert (round(rc[0], 3), round(rc[20], 3), round(rc[-1], 3)) == (3.145, 2.366, 1.571)
    assert (round(gain[0], 3), round(gain[20], 3), round(gain[-1], 3)) == (-1.561, -1.221, -0.874)

"""examples/python/sand_box.py runs and writes a PNG that is not one colour."""
import subprocess
import sys

import pytest

from conftest import ROOT


def test_the_sand_box_example_writes_its_figure(tmp_path):
    pytest.importorskip("matplotlib")
    import matplotlib.image
    import numpy as np
    out = tmp_path / "sand_box.png"
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "sand_box.py"), "--out", str(out),
                           "--seconds", "2.5", "--threads", "2"], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert out.exists() and out.stat().st_size > 0
    image = matplotlib.image.imread(out)
    assert image.ndim == 3 and image.shape[0] > 100 and image.shape[1] > 100
    assert len(np.unique(image.reshape(-1, image.shape[2]), axis=0)) > 1

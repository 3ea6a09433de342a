"""One version: CMakeLists.txt's project(VERSION) is the module's, the wheel's and the files'."""
import importlib.metadata
import re

import mote


def test_the_version_is_the_projects(root):
    cmake = (root / "CMakeLists.txt").read_text()
    version = re.search(r"project\(mote VERSION ([0-9]+\.[0-9]+\.[0-9]+)", cmake).group(1)
    assert mote.__version__ == version
    assert importlib.metadata.version("mote") == version


def test_files_name_the_version_that_wrote_them(tmp_path, root):
    scene = mote.load_scene(str(root / "scenes" / "fountain.scene.json"))
    path = tmp_path / "fountain.scene.json"
    scene.save(str(path))
    assert f'"generator": "mote {mote.__version__}"' in path.read_text()

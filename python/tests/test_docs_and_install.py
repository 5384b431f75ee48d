"""docs/python.md's example runs as written, and an installed module finds its installed configs."""
import os
import pathlib
import re
import subprocess
import sys

from conftest import SOURCE


def test_the_worked_example_in_docs_python_md_runs(tmp_path, monkeypatch):
    text = (SOURCE / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "docs/python.md has no python block"
    # From a directory of its own that sees the repository's docs/, as the page assumes.
    (tmp_path / "docs").symlink_to(SOURCE / "docs")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    scope = {}
    for code in blocks:
        exec(compile(code, "docs/python.md", "exec"), scope)
    assert (tmp_path / "hips.png").stat().st_size > 1000
    assert scope["slippery"].fitness != scope["nominal"].fitness or scope["slippery"].distance != scope["nominal"].distance


def test_the_installed_module_imports_and_reads_the_installed_configs(tmp_path):
    build = os.environ["TAUGAIT_BUILD_DIR"]
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True, capture_output=True,
                   timeout=300)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "dist-packages"
    assert (site / "taugait" / "__init__.pyi").exists()
    env = dict(os.environ, PYTHONPATH=str(site))
    probe = subprocess.run([sys.executable, "-c", "import taugait; print(taugait.__file__); "
                            "print(taugait.Trial().config_dir)"], capture_output=True, text=True, env=env, timeout=120,
                           cwd=tmp_path)
    assert probe.returncode == 0, probe.stderr
    where, configs = probe.stdout.split()
    assert pathlib.Path(where).is_relative_to(site)
    assert pathlib.Path(configs) == prefix / "share" / "taugait" / "configs"

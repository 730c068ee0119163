"""The wheel (`make wheel`): built into a clean directory from this checkout (reusing its cargo
build), installed into a fresh venv, it gives the `spacerobot-fmu` command that exports a robot
from the user's own directory with no Rust toolchain on PATH; the FMUs it writes validate in FMPy
and are the ones `make fmus` packed; the binaries need no newer glibc than the wheel's manylinux
tag says; the heavy dependencies stay extras.

The fresh venv gets FMPy and numpy from this venv through a .pth line (no download), after its
own site-packages, so the package imported there is the wheel's (checked by its __file__)."""

import os
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from email.parser import Parser
from pathlib import Path

import pytest
from fmpy.validation import validate_fmu

from conftest import DIST, ROOT

#: The robot exported from the user's directory, and the FMUs its export writes.
ROBOT_FILES = ["example3d.toml", "example3d.urdf"]
EXPORTED = ["Servicer.fmu", "ServicerPlanner.fmu", "fmi3/Servicer.fmu", "fmi3/ServicerPlanner.fmu"]


def path_without_rust() -> str:
    """PATH without the folders that hold cargo or rustc."""
    folders = os.environ.get("PATH", "").split(os.pathsep)
    return os.pathsep.join(d for d in folders if not any(Path(d, tool).exists() for tool in ("cargo", "rustc")))


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheels")
    run = subprocess.run(["make", "--no-print-directory", "wheel", f"WHEEL_DIR={out}"], cwd=ROOT,
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    wheels = list(out.glob("*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


@pytest.fixture(scope="module")
def venv(wheel, tmp_path_factory) -> Path:
    """A fresh venv with the wheel installed (its dependencies from this venv, see above)."""
    venv = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=60)
    run = subprocess.run([sys.executable, "-m", "pip", "--python", str(venv / "bin" / "python"), "install",
                          "--no-deps", "--no-index", "--disable-pip-version-check", "-q", str(wheel)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    site = Path(subprocess.check_output([venv / "bin" / "python", "-c", "import sysconfig; "
                                         "print(sysconfig.get_paths()['purelib'])"], text=True).strip())
    (site / "repository_venv.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return venv


def run_without_rust(venv: Path, args: list, cwd: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("CARGO_TARGET_DIR", "PYTHONPATH", "VIRTUAL_ENV")}
    env["PATH"] = os.pathsep.join([str(venv / "bin"), path_without_rust()])
    assert shutil.which("cargo", path=env["PATH"]) is None and shutil.which("rustc", path=env["PATH"]) is None
    return subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True, timeout=120)


def test_the_installed_command_exports_a_users_robot_without_rust(venv, tmp_path):
    user = tmp_path / "my_robot"
    user.mkdir()
    for name in ROBOT_FILES:
        shutil.copy(ROOT / "robots" / name, user / name)
    run = run_without_rust(venv, ["spacerobot-fmu", "export", "example3d.toml", "--out", "fmus"], user)
    assert run.returncode == 0, run.stderr
    assert "joints (<arm>.q[i]" in run.stdout
    for name in EXPORTED:
        fmu = user / "fmus" / name
        assert validate_fmu(str(fmu)) == [], name
        # the wheel's library is the one `make fmus` packed
        assert fmu.read_bytes() == (DIST / name).read_bytes(), name


def test_the_installed_package_is_the_wheels_and_runs_an_exported_fmu(venv, tmp_path):
    code = ("import spacerobot_fmu, fmpy; print(spacerobot_fmu.__file__); "
            f"r = fmpy.simulate_fmu({str(DIST / 'Servicer.fmu')!r}, stop_time=0.1, output=['boom.q[1]'], "
            "start_values={'boom.V[1]': 2.0}); print(float(r['boom.q[1]'][-1]))")
    run = run_without_rust(venv, [venv / "bin" / "python", "-c", code], tmp_path)
    assert run.returncode == 0, run.stderr
    package_file, final_angle = run.stdout.split()
    assert Path(package_file).is_relative_to(venv), package_file
    assert float(final_angle) > 1e-6  # the driven joint turned


def test_a_command_without_its_library_says_where_it_looked(venv, tmp_path):
    alone = tmp_path / "bin"
    alone.mkdir()
    shutil.copy(venv / "bin" / "spacerobot-fmu", alone)
    run = run_without_rust(venv, [alone / "spacerobot-fmu", "oscillator", "--out", tmp_path / "out"], tmp_path)
    assert run.returncode != 0
    assert "lib/spacerobot_fmu/libspacerobot_fmu.so" in run.stderr and "--lib PATH" in run.stderr


def newest_glibc(binary: Path) -> tuple[int, ...]:
    symbols = subprocess.run(["objdump", "-T", str(binary)], capture_output=True, text=True, check=True).stdout
    return max(tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_([0-9]+(?:\.[0-9]+)+)", symbols))


def test_the_manylinux_tag_matches_the_glibc_the_binaries_need(wheel, venv):
    tag = re.search(r"-py3-none-manylinux_(\d+)_(\d+)_x86_64\.whl$", wheel.name)
    assert tag, wheel.name
    binaries = [venv / "bin" / "spacerobot-fmu", venv / "lib" / "spacerobot_fmu" / "libspacerobot_fmu.so"]
    assert [newest_glibc(b) for b in binaries] == [tuple(map(int, tag.groups()))] * 2


def test_the_readme_names_the_wheel_and_its_glibc(wheel):
    version = wheel.name.split("-")[1]
    glibc = ".".join(re.search(r"manylinux_(\d+)_(\d+)", wheel.name).groups())
    for readme in (ROOT / "README.md", ROOT / "python" / "README.md"):
        text = readme.read_text()
        assert wheel.name in text or wheel.name.replace(version, "<version>") in text, readme
        assert f"glibc {glibc} or newer" in text, readme


def test_the_heavy_dependencies_stay_extras(wheel):
    with zipfile.ZipFile(wheel) as whl:
        name = next(n for n in whl.namelist() if n.endswith(".dist-info/METADATA"))
        metadata = Parser().parsestr(whl.read(name).decode())
    required = [r for r in metadata.get_all("Requires-Dist") if "extra ==" not in r]
    assert sorted(required) == ["fmpy", "numpy"], required
    assert {"plot", "studies", "libcosim", "all", "test"} <= set(metadata.get_all("Provides-Extra"))

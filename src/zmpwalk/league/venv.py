"""The league server's own virtual environment: create, install rcsssmj pinned, add our robot.

rcsssmj 0.2.1 pins ``mujoco==3.5.0`` while zmpwalk needs 4.0.1, so the server never shares our
environment: it lives in its own venv (default ``~/.cache/zmpwalk/rcsssmj-venv``, or under
``$XDG_CACHE_HOME``) and agents talk to it over TCP only. :func:`setup` is idempotent: an existing
venv with the pinned version is kept, and the robot files are rewritten only when they differ.
pip runs with ``PIP_CONSTRAINT`` cleared, so a machine-wide constraint file cannot veto the pin.
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from zmpwalk.errors import ZmpWalkError
from zmpwalk.league.export import LEAGUE_ROBOT, write_model

RCSSSMJ_VERSION = "0.2.1"
SERVER_SCRIPT = "rcssservermj"


class LeagueSetupError(ZmpWalkError):
    """The server's venv could not be created or rcsssmj could not be installed."""


class InstallUnavailable(LeagueSetupError):
    """No venv could be made or pip could not fetch rcsssmj (no network, no index): the server
    cannot be installed here."""


def default_venv() -> Path:
    """``$XDG_CACHE_HOME/zmpwalk/rcsssmj-venv`` (``~/.cache`` when unset)."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "zmpwalk" / "rcsssmj-venv"


def venv_python(venv: str | Path) -> Path:
    return Path(venv) / "bin" / "python"


def server_executable(venv: str | Path) -> Path:
    return Path(venv) / "bin" / SERVER_SCRIPT


@dataclass(frozen=True)
class ServerInstall:
    """An installed server: venv, rcsssmj version, its robot folder and our model's folder."""

    venv: Path
    version: str
    robots_dir: Path
    model_dir: Path


def _run(cmd: list[str], what: str, env: dict | None = None,
         error: type[LeagueSetupError] = LeagueSetupError) -> str:
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    except OSError as exc:
        raise LeagueSetupError(f"{what}: {exc}") from None
    if out.returncode != 0:
        tail = (out.stderr or out.stdout).strip().splitlines()[-1:] or ["(no output)"]
        raise error(f"{what} failed (exit {out.returncode}): {tail[0]}")
    return out.stdout


def installed_version(venv: str | Path) -> str | None:
    """rcsssmj's version in ``venv``, or None when the venv or the package is missing."""
    py = venv_python(venv)
    if not py.is_file():
        return None
    out = subprocess.run([str(py), "-c", "import importlib.metadata as m; print(m.version('rcsssmj'))"],
                         capture_output=True, text=True, check=False)
    return out.stdout.strip() if out.returncode == 0 else None


def robots_dir(venv: str | Path) -> Path:
    """The server's ``resources/robots`` folder (its loader reads only this one)."""
    code = "import os, rcsssmj; print(os.path.join(os.path.dirname(rcsssmj.__file__), 'resources', 'robots'))"
    return Path(_run([str(venv_python(venv)), "-c", code], "locating rcsssmj's robot folder").strip())


def find_install(venv: str | Path | None = None) -> ServerInstall | None:
    """The install at ``venv`` (default :func:`default_venv`) with our robot, or None."""
    venv = Path(venv) if venv else default_venv()
    version = installed_version(venv)
    if version is None:
        return None
    rd = robots_dir(venv)
    if not (rd / LEAGUE_ROBOT / "robot.xml").is_file():
        return None
    return ServerInstall(venv, version, rd, rd / LEAGUE_ROBOT)


def check_model_compiles(venv: str | Path, model_dir: Path) -> None:
    """Compile our exported model with the server's own MuJoCo (raises on failure)."""
    code = ("import sys, mujoco; m = mujoco.MjSpec.from_file(sys.argv[1]).compile(); "
            "print(mujoco.__version__, m.nu, m.nsensor)")
    _run([str(venv_python(venv)), "-c", code, str(model_dir / "robot.xml")],
         "compiling the exported model with the server's MuJoCo")


def setup(venv: str | Path | None = None, *, log=print) -> ServerInstall:
    """Create the venv if needed, install ``rcsssmj==RCSSSMJ_VERSION``, export our robot into the
    server's robot folder and check it compiles there. Idempotent."""
    venv = Path(venv) if venv else default_venv()
    if installed_version(venv) != RCSSSMJ_VERSION:
        if not venv_python(venv).is_file():
            log(f"creating venv {venv}")
            venv.parent.mkdir(parents=True, exist_ok=True)
            _run([sys.executable, "-m", "venv", str(venv)], f"creating the venv {venv}",
                 error=InstallUnavailable)  # e.g. a Python without ensurepip
        log(f"installing rcsssmj=={RCSSSMJ_VERSION} into {venv}")
        env = {**os.environ, "PIP_CONSTRAINT": "", "PIP_DISABLE_PIP_VERSION_CHECK": "1"}
        _run([str(venv_python(venv)), "-m", "pip", "install", "-q",
              f"rcsssmj=={RCSSSMJ_VERSION}"], f"pip install rcsssmj=={RCSSSMJ_VERSION}", env,
             InstallUnavailable)
    version = installed_version(venv)
    if version != RCSSSMJ_VERSION:
        raise LeagueSetupError(f"rcsssmj {version} in {venv}; expected {RCSSSMJ_VERSION}")
    rd = robots_dir(venv)
    model_dir = write_model(rd)
    check_model_compiles(venv, model_dir)
    log(f"rcsssmj {version} in {venv}; robot {LEAGUE_ROBOT} in {model_dir}")
    return ServerInstall(venv, version, rd, model_dir)

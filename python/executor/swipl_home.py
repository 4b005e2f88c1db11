"""Find the SWI-Prolog home that janus must use, before janus_swi is imported.

A janus_swi linked to a project-local SWI-Prolog picks up another installation's home
(and aborts with "incompatible VM-signature") unless SWI_HOME_DIR names the right one.
The project's entry points call ``ensure_swi_home()`` so that users never set it.
"""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

PROJECT_ROOT = Path(__file__).resolve().parents[2]


def find_swipl() -> str | None:
    """The swipl that setup chose (.deps/swipl.path), else the one on PATH."""
    recorded = PROJECT_ROOT / ".deps" / "swipl.path"
    if recorded.exists():
        path = recorded.read_text().strip()
        if Path(path).exists():
            return path
    return shutil.which("swipl")


def ensure_swi_home() -> None:
    """Set SWI_HOME_DIR from the chosen swipl unless the environment already has it."""
    if os.environ.get("SWI_HOME_DIR"):
        return
    swipl = find_swipl()
    if swipl is None:
        raise RuntimeError("no SWI-Prolog found: run `make setup` (it installs SWI-Prolog 9.2 into .deps/)")
    out = subprocess.run([swipl, "--dump-runtime-variables"], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        if line.startswith("PLBASE="):
            os.environ["SWI_HOME_DIR"] = line.split("=", 1)[1].strip('";')
            return
    raise RuntimeError(f"{swipl} --dump-runtime-variables printed no PLBASE")

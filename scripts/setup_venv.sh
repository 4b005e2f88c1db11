#!/usr/bin/env bash
# Create .venv with the project's pinned Python dependencies and the project itself
# (editable). janus-swi is compiled against the swipl recorded by setup_swipl.sh, which
# must be first on PATH while pip builds it. .venv/.complete is written last and holds
# a hash of pyproject.toml and that swipl, so an interrupted or outdated setup is redone.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
venv="$root/.venv"
stamp="$venv/.complete"
die() { echo "setup-venv: $*" >&2; exit 1; }

[ -f "$root/.deps/swipl.path" ] || die "run scripts/setup_swipl.sh first (make setup does)"
swipl=$(cat "$root/.deps/swipl.path")
# janus-swi is compiled against one swipl: a different one recorded later means a rebuild.
want=$( (cat "$root/pyproject.toml"; echo "$swipl"; "$swipl" --version) | sha256sum | cut -d' ' -f1)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && [ -x "$venv/bin/python" ]; then
    exit 0
fi

python=${PYTHON:-$(command -v python3 || true)}
[ -n "$python" ] || die "no python3 on PATH: install Python 3.10 or newer (apt-get install python3 python3-venv python3-dev)"
"$python" -c 'import sys; sys.exit(sys.version_info < (3, 10))' ||
    die "$python is older than 3.10: install Python 3.10 or newer"
if ! "$python" -c 'import venv, ensurepip' >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" -eq 0 ]; then
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv python3-dev >/dev/null ||
            die "could not install python3-venv with apt-get"
    else
        die "$python has no venv module: install python3-venv"
    fi
fi

rm -f "$stamp"
[ -x "$venv/bin/python" ] || "$python" -m venv "$venv" || die "could not create $venv"
export PATH="$(dirname "$swipl"):$PATH"
export SWI_HOME_DIR=$("$swipl" --dump-runtime-variables | sed -n 's/^PLBASE="\(.*\)";$/\1/p')
"$venv/bin/python" -m pip install -q --upgrade pip >/dev/null || die "pip upgrade failed: is the package index reachable?"
"$venv/bin/python" -m pip install -q -e "$root" || die "pip install failed (see above): is the package index reachable?"
"$venv/bin/python" -c 'import janus_swi, pybullet, trimesh, fcl, matplotlib, tqdm, ray' || die "the venv's packages do not import"
echo "$want" > "$stamp"
echo "setup-venv: $venv ready"

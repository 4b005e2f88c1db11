#!/usr/bin/env bash
# Provide Graphviz's `dot`, which draws the subgoal hierarchy as SVG
# (`chores plan GOAL --tree --format svg`, `make evaluate`). Uses a `dot` on PATH, else
# installs the distribution's graphviz package with apt.
set -euo pipefail

die() { echo "setup-graphviz: $*" >&2; exit 1; }

command -v dot >/dev/null 2>&1 && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 && sudo="sudo" ||
        die "no Graphviz found and not root: install graphviz (its dot) and put it on PATH"
fi
command -v apt-get >/dev/null 2>&1 || die "no Graphviz and no apt-get: install graphviz (its dot) and put it on PATH"
if ! DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq graphviz >/dev/null 2>&1; then
    $sudo apt-get update -qq || die "apt-get update failed: check the network and /etc/apt/sources*"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq graphviz >/dev/null ||
        die "apt-get install graphviz failed"
fi
command -v dot >/dev/null 2>&1 || die "graphviz is installed but dot is not on PATH"
echo "setup-graphviz: using $(command -v dot)"

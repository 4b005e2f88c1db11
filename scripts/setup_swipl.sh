#!/usr/bin/env bash
# Provide SWI-Prolog >= 9.1.12 with library(janus) for the project.
#
# Order of preference:
#   1. a `swipl` on PATH that is new enough and has library(janus);
#   2. the distribution's package, when its candidate version is new enough;
#   3. SWI-Prolog built from the distribution's source of its next release into
#      .deps/swipl (only the packages the project needs).
# Writes the chosen swipl's path to .deps/swipl.path; the Makefile reads it.
# A build is marked finished only by .deps/swipl/.complete, written last, so an
# interrupted setup is redone by the next run.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
deps="$root/.deps"
prefix="$deps/swipl"
min_version=90112        # 9.1.12 as SWI's integer version
next_release=trixie      # the Debian release whose source we build
mkdir -p "$deps"

die() { echo "setup-swipl: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null 2>&1 || die "$2"; }

# usable SWIPL: prints nothing and fails unless SWIPL is new enough and has janus
usable() {
    local swipl=$1
    [ -x "$swipl" ] || return 1
    "$swipl" -g "current_prolog_flag(version, V), V >= $min_version, \
                 absolute_file_name(library(janus), _, [file_type(prolog), access(read)]), halt(0)" \
             -t 'halt(1)' >/dev/null 2>&1
}

record() { echo "$1" > "$deps/swipl.path"; echo "setup-swipl: using $1"; exit 0; }

# 0. already set up by an earlier run
if [ -f "$prefix/.complete" ] && usable "$prefix/bin/swipl"; then
    record "$prefix/bin/swipl"
fi

# 1. a swipl on PATH
if command -v swipl >/dev/null 2>&1 && usable "$(command -v swipl)"; then
    record "$(command -v swipl)"
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 && sudo="sudo" ||
        die "no SWI-Prolog >= 9.1.12 found and not root: install SWI-Prolog 9.2 (with janus) and put swipl on PATH"
fi
need apt-get "no SWI-Prolog >= 9.1.12 on PATH and no apt-get: install SWI-Prolog 9.2 (with janus) and put swipl on PATH"

apt_updated=""
apt_update() {
    [ -n "$apt_updated" ] && return 0
    $sudo apt-get update -qq || die "apt-get update failed: check the network and /etc/apt/sources*"
    apt_updated=yes
}

# 2. the distribution's package
apt_update
candidate=$(apt-cache policy swi-prolog-nox 2>/dev/null | awk '/Candidate:/ {print $2}')
if [ -n "$candidate" ] && [ "$candidate" != "(none)" ] &&
   dpkg --compare-versions "$candidate" ge 9.1.12; then
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq swi-prolog-nox ||
        die "apt-get install swi-prolog-nox failed"
    usable /usr/bin/swipl && record /usr/bin/swipl
fi

# 3. build from the next release's source
echo "setup-swipl: distribution offers swi-prolog ${candidate:-none}; building 9.2 from the $next_release source into $prefix"
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    dpkg-dev cmake ninja-build gcc g++ make pkg-config \
    libgmp-dev libssl-dev zlib1g-dev libncurses-dev libreadline-dev libedit-dev \
    libpcre2-dev libyaml-dev libarchive-dev >/dev/null ||
    die "could not install the build tools (cmake, ninja, gcc, libgmp-dev, ...) with apt-get"

# A deb-src line (never a binary deb line) for the next release on the mirror that is
# already configured, read from the system's own sources.
src_list=/etc/apt/sources.list.d/chores-swipl-src.sources
if [ ! -f "$src_list" ]; then
    mirror=$(grep -hE '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}' | grep -v security | head -n1)
    [ -n "$mirror" ] || mirror=$(grep -hE '^deb ' /etc/apt/sources.list 2>/dev/null | awk '{print $2}' | grep -v security | head -n1)
    [ -n "$mirror" ] || die "no Debian mirror found in /etc/apt/sources*: add one, or install SWI-Prolog 9.2 yourself"
    printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
        "$mirror" "$next_release" | $sudo tee "$src_list" >/dev/null
    apt_updated=""
    apt_update
fi

src="$deps/src"
mkdir -p "$src"
tarball=$(ls "$src"/swi-prolog_9.*.orig.tar.* 2>/dev/null | head -n1 || true)
if [ -z "$tarball" ]; then
    # apt verifies the tarball against the index; it may also report the .dsc as
    # missing and exit non-zero, so the tarball itself is the test of success.
    (cd "$src" && apt-get source --download-only "swi-prolog/$next_release" >/dev/null 2>&1 || true)
    tarball=$(ls "$src"/swi-prolog_9.*.orig.tar.* 2>/dev/null | head -n1 || true)
    [ -n "$tarball" ] || die "could not download the swi-prolog source of $next_release with apt-get source"
fi

build="$src/build"
rm -rf "$src/swipl-src" "$build" "$prefix"
mkdir -p "$src/swipl-src"
tar -xf "$tarball" -C "$src/swipl-src" --strip-components=1
python=$(command -v python3 || true)
cmake -S "$src/swipl-src" -B "$build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DSWIPL_PACKAGES_X=OFF -DSWIPL_PACKAGES_JAVA=OFF -DSWIPL_PACKAGES_ODBC=OFF \
    -DSWIPL_PACKAGES_BDB=OFF -DSWIPL_PACKAGES_QT=OFF -DSWIPL_PACKAGES_GUI=OFF \
    -DINSTALL_DOCUMENTATION=OFF -DBUILD_TESTING=OFF \
    ${python:+-DPython_EXECUTABLE="$python" -DPython3_EXECUTABLE="$python"} \
    >"$src/cmake.log" 2>&1 || die "cmake configure failed; see $src/cmake.log"
ninja -C "$build" >"$src/build.log" 2>&1 || die "build failed; see $src/build.log"
ninja -C "$build" install >"$src/install.log" 2>&1 || die "install failed; see $src/install.log"
usable "$prefix/bin/swipl" || die "the built swipl in $prefix lacks library(janus); see $src/cmake.log"
touch "$prefix/.complete"
rm -rf "$src/swipl-src" "$build"
record "$prefix/bin/swipl"

#!/bin/bash
# Fetch TetGen 1.5.0's published source (tetgen.cxx, tetgen.h, predicates.cxx, LICENSE) into
# the folder $1 (skipped when it is there). It comes from Debian's archive: the source package
# of Debian 12's `tetgen` program, which apt checks against the archive's signed index. Debian
# ships the program but no library; Filters/Core/CMakeLists.txt compiles these files into one.
# TetGen is AGPL v3 (its LICENSE is copied beside the source).
set -euo pipefail
dest="${1:?usage: fetch-tetgen.sh <destination folder>}"
if [ -f "$dest/tetgen.cxx" ] && [ -f "$dest/predicates.cxx" ] && [ -f "$dest/tetgen.h" ]; then
  exit 0
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial" "$work/sources"
cat > "$work/sources/debian-src.sources" <<SOURCES
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
# A private source list and package index: the machine's apt configuration is not changed.
apt=(apt-get -qq -o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$work/sources"
  -o Dir::State::Lists="$work/lists" -o APT::Sandbox::User=root)
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO "${apt[@]}" update
(cd "$work" && $SUDO "${apt[@]}" source --download-only tetgen=1.5.0-5)
tar xzf "$work/tetgen_1.5.0.orig.tar.gz" -C "$work"
mkdir -p "$dest"
cp "$work"/tetgen1.5.0/{tetgen.cxx,tetgen.h,predicates.cxx,LICENSE} "$dest/"
echo "TetGen 1.5.0 source in $dest (AGPL v3: $dest/LICENSE)"

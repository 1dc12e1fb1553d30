#!/usr/bin/env bash
# Fetch the pinned LAMMPS source (4 Feb 2025), verify its checksum and unpack it into a cache
# outside the repository. Prints the path of the unpacked source tree on its last line.
#
# Sources, in order:
#   1. LAMMPS_SOURCE_DIR given by the user (used as is, only checked for cmake/CMakeLists.txt);
#   2. the cache (CRUSHABLE_CACHE, default ${XDG_CACHE_HOME:-$HOME/.cache}/crushable);
#   3. Debian's source package lammps 20250204+dfsg.1-2 of the release trixie, fetched with
#      `apt-get source --download-only` through a private apt configuration (the system's apt
#      set-up is left untouched);
#   4. the upstream release tarball of the same version (machines without Debian's archive).
set -euo pipefail

readonly LAMMPS_VERSION_TAG="stable_4Feb2025"
readonly DEB_VERSION="20250204+dfsg.1-2"
readonly DEB_RELEASE="trixie"
readonly DEB_ORIG="lammps_20250204+dfsg.1.orig.tar.xz"
readonly DEB_ORIG_SIZE=132367436
readonly DEB_ORIG_SHA256="3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7"
readonly UPSTREAM_URL="https://github.com/lammps/lammps/archive/refs/tags/${LAMMPS_VERSION_TAG}.tar.gz"
# Checksum of the upstream tarball; set LAMMPS_UPSTREAM_SHA256 to verify it on machines that use it.
readonly UPSTREAM_SHA256="${LAMMPS_UPSTREAM_SHA256:-}"

log() { echo "[fetch_lammps] $*" >&2; }
die() { echo "[fetch_lammps] ERROR: $*" >&2; exit 1; }

is_lammps_tree() { [ -f "$1/cmake/CMakeLists.txt" ] && [ -f "$1/src/version.h" ]; }

if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
  is_lammps_tree "$LAMMPS_SOURCE_DIR" ||
    die "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR is not a LAMMPS source tree (no cmake/CMakeLists.txt)"
  grep -q '4 Feb 2025' "$LAMMPS_SOURCE_DIR/src/version.h" ||
    log "warning: LAMMPS_SOURCE_DIR is not LAMMPS 4 Feb 2025; the package is tested only with that version"
  echo "$LAMMPS_SOURCE_DIR"
  exit 0
fi

cache="${CRUSHABLE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/crushable}"
tree="$cache/lammps-$LAMMPS_VERSION_TAG"
mkdir -p "$cache"

if is_lammps_tree "$tree" && [ -f "$tree/.crushable-verified" ]; then
  log "using cached LAMMPS source $tree"
  echo "$tree"
  exit 0
fi

sha_ok() { # file expected-sha256
  [ -n "$2" ] && [ "$(sha256sum "$1" | cut -d' ' -f1)" = "$2" ]
}

# Write a private apt configuration whose only sources are deb-src twins of this machine's own
# main-archive 'deb' entries, pointed at the release $DEB_RELEASE.
private_apt_sources() { # outdir
  local out="$1" codename uris signed
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  : > "$out/crushable-src.sources"
  # deb822 files: take each stanza whose Types has 'deb' and whose Suites has the bare codename
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk -v code="$codename" -v rel="$DEB_RELEASE" '
      function flush() {
        if (types ~ /(^| )deb( |$)/ && (" " suites " ") ~ (" " code " ") && uris != "") {
          print "Types: deb-src"; print "URIs: " uris; print "Suites: " rel
          print "Components: main"; if (signed != "") print "Signed-By: " signed; print ""
        }
        types = ""; suites = ""; uris = ""; signed = ""
      }
      /^[[:space:]]*$/ { flush(); next }
      /^#/ { next }
      /^Types:/ { sub(/^Types:[[:space:]]*/, ""); types = $0 }
      /^Suites:/ { sub(/^Suites:[[:space:]]*/, ""); suites = $0 }
      /^URIs:/ { sub(/^URIs:[[:space:]]*/, ""); uris = $0 }
      /^Signed-By:/ { sub(/^Signed-By:[[:space:]]*/, ""); signed = $0 }
      END { flush() }' "$f" >> "$out/crushable-src.sources"
  done
  # one-line format: "deb [opts] URI suite components"
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk -v code="$codename" -v rel="$DEB_RELEASE" '
      $1 == "deb" {
        i = 2; if ($2 ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
        if ($(i+1) == code) { print "Types: deb-src"; print "URIs: " $i; print "Suites: " rel; print "Components: main"; print "" }
      }' "$f" >> "$out/crushable-src.sources"
  done
  [ -s "$out/crushable-src.sources" ]
}

fetch_from_debian() { # workdir -> leaves $DEB_ORIG in workdir
  local work="$1" apt
  command -v apt-get > /dev/null || return 1
  apt="$work/apt"
  mkdir -p "$apt/sources.list.d" "$apt/lists/partial" "$apt/cache/archives/partial"
  private_apt_sources "$apt/sources.list.d" || { log "no Debian 'deb' entries found on this machine"; return 1; }
  local opts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$apt/sources.list.d"
              -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache=$apt/cache"
              -o "Dir::Cache::pkgcache=" -o "Dir::Cache::srcpkgcache="
              -o "APT::Sandbox::User=root")
  log "apt-get update (private configuration, release $DEB_RELEASE, sources only)"
  apt-get "${opts[@]}" -qq update >&2 || { log "private apt-get update failed"; return 1; }
  log "apt-get source --download-only lammps=$DEB_VERSION"
  # The .dsc may answer 404 on some mirrors; only the upstream tarball matters and is verified below,
  # so apt's messages are shown only when the tarball did not come.
  (cd "$work" && apt-get "${opts[@]}" -q source --download-only "lammps=$DEB_VERSION" > "$work/apt-source.log" 2>&1) || true
  [ -f "$work/$DEB_ORIG" ] || { cat "$work/apt-source.log" >&2; return 1; }
}

fetch_from_upstream() { # workdir -> leaves upstream.tar.gz in workdir
  local work="$1"
  command -v curl > /dev/null || command -v wget > /dev/null || return 1
  log "downloading $UPSTREAM_URL"
  if command -v curl > /dev/null; then
    curl -fL --retry 3 -o "$work/upstream.tar.gz" "$UPSTREAM_URL" >&2 || return 1
  else
    wget -O "$work/upstream.tar.gz" "$UPSTREAM_URL" >&2 || return 1
  fi
}

unpack() { # tarball
  local tmp="$cache/unpack.$$"
  rm -rf "$tmp" && mkdir -p "$tmp"
  log "unpacking $(basename "$1")"
  tar -xf "$1" -C "$tmp"
  local top
  top=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d | head -1)
  is_lammps_tree "$top" || die "$(basename "$1") does not hold a LAMMPS source tree"
  rm -rf "$tree"
  mv "$top" "$tree"
  rm -rf "$tmp"
  touch "$tree/.crushable-verified"
}

work="$cache/download"
mkdir -p "$work"

if [ -f "$work/$DEB_ORIG" ] && sha_ok "$work/$DEB_ORIG" "$DEB_ORIG_SHA256"; then
  log "using already downloaded $DEB_ORIG"
elif fetch_from_debian "$work"; then
  :
fi
if [ -f "$work/$DEB_ORIG" ]; then
  size=$(stat -c %s "$work/$DEB_ORIG")
  [ "$size" = "$DEB_ORIG_SIZE" ] || die "$DEB_ORIG has $size bytes, expected $DEB_ORIG_SIZE; delete $work and retry"
  sha_ok "$work/$DEB_ORIG" "$DEB_ORIG_SHA256" || die "$DEB_ORIG fails its sha256 check; delete $work and retry"
  log "verified $DEB_ORIG (sha256 $DEB_ORIG_SHA256)"
  unpack "$work/$DEB_ORIG"
  rm -rf "$work/apt"
  echo "$tree"
  exit 0
fi

log "Debian's source package could not be fetched; trying the upstream release tarball"
fetch_from_upstream "$work" || die "could not fetch LAMMPS; set LAMMPS_SOURCE_DIR to an unpacked LAMMPS 4 Feb 2025 source tree"
if [ -n "$UPSTREAM_SHA256" ]; then
  sha_ok "$work/upstream.tar.gz" "$UPSTREAM_SHA256" || die "upstream LAMMPS tarball fails its sha256 check"
else
  die "the upstream tarball has no pinned checksum here; check it and set LAMMPS_UPSTREAM_SHA256=<sha256> to use it"
fi
unpack "$work/upstream.tar.gz"
echo "$tree"

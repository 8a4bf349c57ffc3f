#!/usr/bin/env bash
# Makes the Debian package of a coagulum build (cpack -G DEB) in a temporary
# directory and checks its contents and its Depends field: every library that
# the program and libcoagulum_core.so need is provided by a package it names.
#   check_deb.sh BUILD_DIR CPACK
# Exits 77 (skipped) on a system without dpkg.
set -euo pipefail
build_dir=$1 cpack=$2

for tool in dpkg dpkg-deb readelf ldconfig; do
  command -v "$tool" >/dev/null || { echo "no $tool: skipped"; exit 77; }
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/coagulum-deb.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

echo "== cpack -G DEB"
"$cpack" -G DEB --config "$build_dir/CPackConfig.cmake" -B "$tmp/out"
debs=("$tmp"/out/coagulum_*.deb)
[ -f "${debs[0]}" ] || fail "cpack made no coagulum_*.deb"
deb=${debs[0]}
echo "$deb"

echo "== fields"
dpkg-deb -f "$deb" Package Version Maintainer Depends Description
[ "$(dpkg-deb -f "$deb" Package)" = coagulum ] || fail "package name"
for field in Version Maintainer Depends Description; do
  [ -n "$(dpkg-deb -f "$deb" "$field")" ] || fail "no $field field"
done

echo "== contents"
contents=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/coagulum ./usr/lib/libcoagulum_core.so ./usr/lib/cmake/coagulum/coagulumConfig.cmake \
  ./usr/lib/cmake/coagulum/coagulumConfigVersion.cmake ./usr/include/coagulum/framework/api/registry.hpp; do
  grep -qxF "$f" <<<"$contents" || fail "$f is not in the package"
done
grep -qE '^\./usr/lib/libcoagulum_core\.so\.[0-9]' <<<"$contents" || fail "no versioned library"

echo "== Depends covers the libraries needed"
dpkg-deb -x "$deb" "$tmp/root"
depends=$(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed -E 's/^ *//; s/[ (].*//')
shipped=$(find "$tmp/root" -name '*.so*' -printf '%f\n')
# The package that holds a library file, trying its other names (a symbolic
# link's target; /lib and /usr/lib, which are one directory on Debian 12).
owner() {
  local p candidates=("$1" "$(readlink -f "$1")")
  for p in "${candidates[@]}"; do
    case $p in /usr/lib/*) candidates+=("${p#/usr}") ;; /lib/*) candidates+=("/usr$p") ;; esac
  done
  for p in "${candidates[@]}"; do
    # "pkg:amd64: /path" -> pkg
    dpkg -S "$p" 2>/dev/null | sed -E 's/: \/.*//; s/:[a-z0-9]+$//' && return 0
  done
  return 1
}
missing=()
for elf in "$tmp/root/usr/bin/coagulum" "$tmp"/root/usr/lib/libcoagulum_core.so.*; do
  [ -L "$elf" ] && continue
  resolved=$(LD_LIBRARY_PATH="$tmp/root/usr/lib" ldd "$elf")
  for soname in $(readelf -d "$elf" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    grep -qxF "$soname" <<<"$shipped" && continue
    # "soname => /path (addr)", or for the dynamic loader "/path (addr)".
    path=$(awk -v s="$soname" '($1 == s && $2 == "=>") {print $3; exit}
      (substr($1, length($1) - length(s)) == "/" s) {print $1; exit}' <<<"$resolved")
    [ -n "$path" ] && [ "$path" != "not" ] || fail "${elf##*/} needs $soname, which is not found"
    pkg=$(owner "$path") || fail "no package holds $path (needed by ${elf##*/})"
    # The package, or a name it provides (libboost-regex1.74.0 provides
    # libboost-regex1.74.0-icu72, the name dpkg-shlibdeps uses).
    names=$(echo "$pkg"; dpkg-query -W -f='${Provides}' "$pkg" 2>/dev/null |
      tr ',' '\n' | sed -E 's/^ *//; s/[ (].*//')
    grep -qxFf <(grep . <<<"$names") <<<"$depends" || missing+=("$soname ($pkg)")
  done
done
((${#missing[@]} == 0)) || fail "Depends lacks the packages of: $(printf '%s\n' "${missing[@]}" | sort -u | tr '\n' ' ')"
echo "Debian package: ok"

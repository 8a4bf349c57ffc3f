#!/usr/bin/env bash
# Installs a coagulum build into a temporary prefix, builds examples/example_force
# against the installed package with find_package(coagulum), and loads the
# plug-in with the installed program. Fails if any step fails.
#   check_install.sh BUILD_DIR SOURCE_DIR CMAKE [-DVAR=VALUE ...]
# The -D options go to the plug-in's configuration (compiler, build type, flags).
set -euo pipefail
build_dir=$1 source_dir=$2 cmake=$3
shift 3

tmp=$(mktemp -d "${TMPDIR:-/tmp}/coagulum-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

step() { echo "== $*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

step "install into $prefix"
"$cmake" --install "$build_dir" --prefix "$prefix"
for f in bin/coagulum lib/cmake/coagulum/coagulumConfig.cmake \
  lib/cmake/coagulum/coagulumConfigVersion.cmake lib/cmake/coagulum/coagulumTargets.cmake \
  include/coagulum/framework/api/registry.hpp include/coagulum/framework/api/terms.hpp \
  include/coagulum/framework/engine/scene.hpp; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
ls "$prefix"/lib/libcoagulum_core.so.* >/dev/null 2>&1 || fail "no versioned libcoagulum_core.so.*"
for d in app config io analysis; do
  [ ! -e "$prefix/include/coagulum/framework/$d" ] || fail "framework/$d headers are installed"
done
[ ! -e "$prefix/include/coagulum/cli" ] || fail "cli headers are installed"

step "the installed headers include only installed headers"
while IFS= read -r line; do
  header=${line%%:*}
  inc=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"${line#*:}")
  [ -f "$prefix/include/coagulum/$inc" ] ||
    fail "${header#"$prefix/"} includes \"$inc\", which is not installed"
done < <(grep -rH '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$prefix/include/coagulum" || true)

step "the installed program uses the installed library"
core=$(ldd "$prefix/bin/coagulum" | awk '$1 ~ /^libcoagulum_core/ {print $3}')
[ -n "$core" ] && [ "$(readlink -f "$core")" = "$(readlink -f "$prefix"/lib/libcoagulum_core.so.*.*.*)" ] ||
  fail "bin/coagulum loads '$core', not the installed libcoagulum_core.so"

step "build examples/example_force against the installed package"
generator=("Unix Makefiles")
command -v ninja >/dev/null && generator=(Ninja)
# A copy of the example's sources, so that nothing is written in the source tree.
cp -r "$source_dir/examples/example_force" "$tmp/src"
"$cmake" -S "$tmp/src" -B "$tmp/build" -G "${generator[0]}" "$@" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
found=$(sed -n 's/^coagulum_DIR:[A-Z]*=//p' "$tmp/build/CMakeCache.txt")
[ "$found" = "$prefix/lib/cmake/coagulum" ] || fail "find_package(coagulum) found '$found'"
"$cmake" --build "$tmp/build"
plugin=$tmp/build/libexample_force.so
[ -f "$plugin" ] || fail "no $plugin"

step "the installed program loads it"
out=$("$prefix/bin/coagulum" plugins --load "$plugin")
# The plug-in's name (examples/example_force/example_force.cpp), shown with the
# library it came from.
grep -E "^ *example_exponential .*$plugin" <<<"$out" ||
  fail "'coagulum plugins --load' does not list example_exponential from $plugin:
$out"
echo "install and find_package: ok"

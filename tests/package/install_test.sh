#!/usr/bin/env bash
# The installed package, end to end (ctest: package_install). Installs this
# build into a fresh prefix, builds tests/package/consumer against it with
# find_package(naobox) and runs it, then runs the installed naobox from
# another folder, NAOBOX_DATA_DIR unset, to show that it reads the prefix's
# data and not the source tree's.
#
#   install_test.sh CMAKE BUILD_DIR CONFIG CXX_COMPILER CXX_FLAGS EXE_LINKER_FLAGS GENERATOR
#
# The compiler and flags are the build's, so that an ASan build's libraries
# link into an ASan consumer.
set -euo pipefail
[ $# -eq 7 ] || { echo "usage: $0 CMAKE BUILD_DIR CONFIG CXX_COMPILER CXX_FLAGS EXE_LINKER_FLAGS GENERATOR" >&2; exit 2; }
cmake=$1 build=$2 config=$3 cxx=$4 cxx_flags=$5 linker_flags=$6 generator=$7
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/naobox-package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
tmp=$(realpath "$tmp")  # the installed naobox sees its own path with links resolved
prefix=$tmp/prefix
unset NAOBOX_DATA_DIR

say() { echo "install_test: $*"; }
fail() { echo "install_test: FAILED: $*" >&2; exit 1; }
# Runs a command quietly; shows its output when it fails.
quiet() {
  local log=$tmp/last.log
  "$@" >"$log" 2>&1 || { cat "$log"; fail "$*"; }
}

say "installing $build into $prefix"
quiet "$cmake" --install "$build" --config "$config" --prefix "$prefix"
for f in bin/naobox include/naobox/scenarios/simulation.h share/naobox/robots/nao/nao.urdf \
         share/naobox/scenarios/default.yaml share/naobox/scenarios/table1/straight.yaml \
         share/bash-completion/completions/naobox; do
  [ -e "$prefix/$f" ] || fail "$f not installed"
done
config_file=$(find "$prefix" -name naoboxConfig.cmake)
[ -n "$config_file" ] || fail "naoboxConfig.cmake not installed"
# The package must stand on its own: no path into the source or build tree.
if grep -rl -e "$source_dir" -e "$(realpath "$build")" "$(dirname "$config_file")"; then
  fail "the package files above name the source or build tree"
fi

say "building the consumer (tests/package/consumer) against it"
quiet "$cmake" -S "$here/consumer" -B "$tmp/consumer" -G "$generator" -DCMAKE_BUILD_TYPE="$config" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$cxx_flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$linker_flags"
quiet "$cmake" --build "$tmp/consumer" --config "$config" -j2

say "running it: 0.3 s of the bundled default fight"
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
# Not in <prefix>/bin, so it is told where the data is.
NAOBOX_DATA_DIR="$prefix/share/naobox" "$tmp/consumer/short_fight" >"$tmp/short_fight.out" 2>&1 ||
  { cat "$tmp/short_fight.out"; fail "short_fight"; }
grep -qx "data: $prefix/share/naobox" "$tmp/short_fight.out" || { cat "$tmp/short_fight.out"; fail "short_fight's data folder"; }
grep -q '"simulated_s": 0.3' "$tmp/short_fight.out" || { cat "$tmp/short_fight.out"; fail "short_fight's report"; }

say "running the installed naobox from $tmp/elsewhere"
quiet "$prefix/bin/naobox" validate "$prefix/share/naobox/scenarios/default.yaml"
# Which data folder it reads: for a model found nowhere it lists where it looked.
cat >probe.yaml <<'YAML'
name: probe
robots: {red: {urdf: robots/nao/absent.urdf}, blue: {pose: guard}}
YAML
status=0
"$prefix/bin/naobox" validate probe.yaml 2>"$tmp/probe.err" || status=$?
[ "$status" -eq 2 ] || { cat "$tmp/probe.err"; fail "validate probe.yaml: exit $status, not 2"; }
grep -qF "$prefix/share/naobox/robots/nao/absent.urdf" "$tmp/probe.err" ||
  { cat "$tmp/probe.err"; fail "the installed naobox does not look in $prefix/share/naobox"; }

# The Python module, when the build has it (not under the sanitizers).
module_init=$(find "$prefix" -path '*/dist-packages/naobox/__init__.py' | head -n 1)
if [ -n "$module_init" ] && [ -x /usr/bin/python3 ]; then
  say "importing the installed Python module"
  cd "$prefix/share/naobox"
  PYTHONPATH=$(dirname "$(dirname "$module_init")") /usr/bin/python3 -c "
import naobox
assert naobox.project_dir() == '$prefix/share/naobox', naobox.project_dir()
print(naobox.run('scenarios/stand.yaml')['status'])" >"$tmp/python.out" 2>&1 ||
    { cat "$tmp/python.out"; fail "the installed Python module"; }
  grep -qx ok "$tmp/python.out" || { cat "$tmp/python.out"; fail "the installed Python module's run"; }
fi
say "ok ($(du -sh "$prefix" | cut -f1) installed)"

#!/usr/bin/env bash
# The bash completion script (ctest: bash_completion), as bash runs it:
# sourced, COMP_WORDS and COMP_CWORD set for a command line, the completion
# function called, COMPREPLY checked. The program's hidden `names` command,
# which the script asks, is checked against `naobox --help` and
# `naobox help COMMAND`.
#
#   completion_test.sh COMPLETION_SCRIPT NAOBOX
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: $0 COMPLETION_SCRIPT NAOBOX" >&2; exit 2; }
script=$1
naobox=$(realpath "$2")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/naobox-completion.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0

# shellcheck source=/dev/null
source "$script" || { echo "FAILED: $script does not source"; exit 1; }
complete -p naobox | grep -q -- '-F _naobox' || { echo "FAILED: no completion registered for naobox"; exit 1; }

# What the completion offers for a command line whose last word is being
# completed, sorted, on one line.
offered() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _naobox
  printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ' | sed 's/ $//'
}

# expect "WORDS OFFERED" WORD...: the first argument is the whole expected answer.
expect() {
  local want=$1
  shift
  local got
  got=$(offered "$@")
  if [[ $got != "$want" ]]; then
    echo "FAILED: completing '$*|': expected '$want', got '$got'"
    failures=$((failures + 1))
  fi
}

# The program's own lists, from its help: the commands, a command's options.
help_commands() {
  "$naobox" --help | sed -n '/^Subcommands:/,/^$/p' | awk 'NR > 1 && NF { print $1 }' | sort | tr '\n' ' ' | sed 's/ $//'
}
help_options() {
  "$naobox" "$1" --help | sed -n '/^Options:/,/^$/p' | awk 'NR > 1 && $1 ~ /^-/ { print $1 }' | tr ',' '\n' |
    sort | tr '\n' ' ' | sed 's/ $//'
}

commands=$(help_commands)
[[ -n $commands ]] || { echo "FAILED: no commands in naobox --help"; exit 1; }
[[ " $commands " == *" run "* && " $commands " == *" validate "* ]] || echo "FAILED: naobox --help lists '$commands'"

# Commands, from the program.
expect "$commands" "$naobox" ""
expect "validate" "$naobox" va
expect "--help --version" "$naobox" --
expect "$commands" "$naobox" help ""

# Every command's options are its help's.
for command in $commands; do
  expect "$(help_options "$command")" "$naobox" "$command" -
done
expect "--seed --set" "$naobox" run --se
expect "--seed --set" "$naobox" validate fight.yaml --set duration_s=2 --se

# The cameras, from the program, and the ones the docs name among them.
cameras=$("$naobox" names cameras | sort | tr '\n' ' ' | sed 's/ $//')
for camera in side front overhead attacker orbit; do
  [[ " $cameras " == *" $camera "* ]] || { echo "FAILED: camera $camera missing from '$cameras'"; failures=$((failures + 1)); }
done
expect "$cameras" "$naobox" run scenario.yaml --camera ""
expect "orbit overhead" "$naobox" run scenario.yaml --camera o
expect "orbit overhead" "$naobox" run scenario.yaml --camera = o  # --camera=o, as bash splits it

# Values with nothing to offer: a number, a size, PATH=VALUE.
expect "" "$naobox" run scenario.yaml --fps ""
expect "" "$naobox" run scenario.yaml --seed ""
expect "" "$naobox" run scenario.yaml --set ""
expect "" "$naobox" run scenario.yaml --set physics.step_s = ""
# Runs at once: 1 up to the cores.
expect "$(seq 1 "$(nproc)" | sort | tr '\n' ' ' | sed 's/ $//')" "$naobox" run a.yaml b.yaml -j ""
expect "$(seq 1 "$(nproc)" | grep '^1' | sort | tr '\n' ' ' | sed 's/ $//')" "$naobox" run a.yaml b.yaml --jobs 1

# Files: scenarios for run and validate, models for model, folders for --out.
mkdir -p "$tmp/files/sub folder" && cd "$tmp/files" || exit 1
touch fight.yaml other.yml robot.urdf notes.txt
expect "fight.yaml other.yml sub folder" "$naobox" run ""
expect "fight.yaml" "$naobox" validate f
expect "fight.yaml other.yml sub folder" "$naobox" validate fight.yaml ""
expect "fight.yaml other.yml sub folder" "$naobox" run fight.yaml -j 2 ""  # several scenarios
expect "robot.urdf sub folder" "$naobox" model ""
expect "sub folder" "$naobox" run fight.yaml --out ""
expect "sub folder" "$naobox" table --dir ""
expect "" "$naobox" table ""  # table takes no file
touch 'odd [*].yaml'          # a name that would glob, offered as it is
expect "odd [*].yaml" "$naobox" run od

# A program that cannot be run offers nothing, quietly.
expect "" /no/such/naobox ""

if ((failures > 0)); then
  echo "completion_test: $failures FAILED"
  exit 1
fi
echo "completion_test: ok"

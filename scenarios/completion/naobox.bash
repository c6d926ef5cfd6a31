# bash completion for naobox: installed as
# <prefix>/share/bash-completion/completions/naobox, where bash-completion
# loads it the first time naobox is completed; or source it from ~/.bashrc:
#   source scenarios/completion/naobox.bash
#
# The commands, each command's options and the camera names come from the
# program itself (the hidden `naobox names commands|options COMMAND|cameras`),
# so that they cannot fall out of step with it. What is known here is only
# which arguments are files (YAML scenarios, URDF models, folders) and that
# run -j takes a number of runs, up to the cores.
# tests/scenarios/completion_test.sh checks it.

# The program being completed, as typed ("naobox", "build/naobox"), asked for
# names; nothing when it cannot be run.
_naobox_names() {
  local program=$1
  shift
  [[ $program == "~"* ]] && program=${HOME}${program:1}
  "$program" names "$@" 2>/dev/null
}

# compgen's answers (one a line, spaces and all, never globbed) added to COMPREPLY.
_naobox_add() {
  mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen "$@")
}

# Folders and the files whose names end in one of the given extensions.
_naobox_files() {
  local cur=$1 extension
  shift
  compopt -o filenames 2>/dev/null  # folders get their '/', and names are quoted
  _naobox_add -d -- "$cur"
  for extension in "$@"; do
    _naobox_add -f -X "!*.$extension" -- "$cur"
  done
}

_naobox_folders() {
  compopt -o filenames 2>/dev/null
  _naobox_add -d -- "$1"
}

_naobox() {
  local program=${COMP_WORDS[0]}
  local cur=${COMP_WORDS[COMP_CWORD]} prev=""
  ((COMP_CWORD > 0)) && prev=${COMP_WORDS[COMP_CWORD - 1]}
  COMPREPLY=()
  # bash splits "--camera=fr" at '=' ("--camera" "=" "fr"): the option is the word before it.
  if [[ $cur == "=" ]]; then
    cur=""
    prev=${COMP_WORDS[COMP_CWORD - 1]}
  elif [[ $prev == "=" ]] && ((COMP_CWORD >= 2)); then
    prev=${COMP_WORDS[COMP_CWORD - 2]}
    # "--set physics.step_s=..." is a value, not an option's.
    [[ $prev == -* ]] || return 0
  fi

  # The command: the first word that is not an option (naobox's own options take no value).
  local command="" i
  for ((i = 1; i < COMP_CWORD; i++)); do
    if [[ ${COMP_WORDS[i]} != -* ]]; then
      command=${COMP_WORDS[i]}
      break
    fi
  done
  if [[ -z $command ]]; then
    if [[ $cur == -* ]]; then
      _naobox_add -W "--help --version" -- "$cur"
    else
      _naobox_add -W "$(_naobox_names "$program" commands)" -- "$cur"
    fi
    return 0
  fi

  local options valued="" option
  options=$(_naobox_names "$program" options "$command")
  for option in $options; do
    [[ $option == *= ]] && valued+=" ${option%=} "
  done

  # An option's value.
  if [[ $prev == -* && $valued == *" $prev "* ]]; then
    case $prev in
      --camera) _naobox_add -W "$(_naobox_names "$program" cameras)" -- "$cur" ;;
      --out | --dir) _naobox_folders "$cur" ;;
      -j | --jobs) _naobox_add -W "$(seq 1 "$(nproc 2>/dev/null || echo 1)")" -- "$cur" ;;  # runs at once: up to the cores
      *) ;;  # a number, a size, PATH=VALUE: nothing to offer
    esac
    return 0
  fi
  if [[ $cur == -* ]]; then
    _naobox_add -W "${options//=/}" -- "$cur"
    return 0
  fi
  case $command in
    run | validate) _naobox_files "$cur" yaml yml ;;
    model | bound) _naobox_files "$cur" urdf ;;
    plot) _naobox_folders "$cur" ;;
    help) _naobox_add -W "$(_naobox_names "$program" commands)" -- "$cur" ;;
    table) ;;  # no arguments but options
    *)
      compopt -o default 2>/dev/null  # a command this script does not know: any file
      ;;
  esac
  return 0
}

complete -F _naobox naobox

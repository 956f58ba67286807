#!/usr/bin/env bash
# pantopt's own mutation check (on demand, not in CI): each one-line mutant of scripts/mutants.txt
# is applied to a scratch copy of the working tree, the test targets it names are rebuilt and the
# tests it names run (ctest -R); a mutant is killed when they fail. Prints one row per mutant and
# exits non-zero when any survived (or its line is no longer found, or it did not build).
#
#   scripts/mutants.sh                 # every mutant
#   scripts/mutants.sh 'doe-|core-'    # the mutants whose id matches an (extended) regex
#   nice -n 10 scripts/mutants.sh      # as it is meant to run on a shared machine
#
# The scratch copy and its build directory stay in $PANTOPT_MUTANTS_DIR (default
# ${TMPDIR:-/tmp}/pantopt-mutants: src/ and src/build/), so a second run rebuilds only what changed;
# with ccache the first build reuses the objects of the repository's own build/ (same relative
# paths under CCACHE_BASEDIR). PANTOPT_MUTANTS_JOBS sets the build and ctest parallelism (2).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
list="$root/scripts/mutants.txt"
select=${1:-.}
work=${PANTOPT_MUTANTS_DIR:-${TMPDIR:-/tmp}/pantopt-mutants}
jobs=${PANTOPT_MUTANTS_JOBS:-2}
src="$work/src"
build="$src/build"
mkdir -p "$src"

# The scratch copy: tracked and new (not ignored) files of the working tree; files whose content
# did not change keep their time stamps, so make rebuilds only what differs.
python3 - "$root" "$src" <<'EOF'
import filecmp, os, shutil, subprocess, sys
root, dest = sys.argv[1], sys.argv[2]
files = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others",
                        "--exclude-standard"], check=True, capture_output=True).stdout
for name in filter(None, files.decode().split("\0")):
    a, b = os.path.join(root, name), os.path.join(dest, name)
    if not os.path.isfile(a) or os.path.islink(a):
        continue
    if os.path.isfile(b) and filecmp.cmp(a, b, shallow=False):
        continue
    os.makedirs(os.path.dirname(b), exist_ok=True)
    shutil.copy2(a, b)
EOF

export CCACHE_BASEDIR="$src"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPANTOPT_WERROR=ON \
  -DPANTOPT_BUILD_BENCH=OFF "${launcher[@]}" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }

# The mutants: id @@ file @@ line text @@ replacement @@ targets @@ ctest regex.
ids=() files=() froms=() tos=() targets=() regexes=()
while IFS= read -r line; do
  case "$line" in '#'* | '') continue ;; esac
  mapfile -t f < <(python3 -c 'import sys; print("\n".join(sys.argv[1].split(" @@ ")))' "$line")
  [ ${#f[@]} -eq 6 ] || { echo "mutants.txt: not 6 fields: $line" >&2; exit 2; }
  [[ "${f[0]}" =~ $select ]] || continue
  ids+=("${f[0]}") files+=("${f[1]}") froms+=("${f[2]}") tos+=("${f[3]}")
  targets+=("${f[4]}") regexes+=("${f[5]}")
done <"$list"
[ ${#ids[@]} -gt 0 ] || { echo "no mutant id matches '$select'" >&2; exit 2; }

# Rebuilds the given targets and runs the tests selected by a ctest option and its value (-R
# REGEX, or -I 0,0,0,N,... for test numbers); output to a log.
build_and_test() {
  local log=$1 option=$2 value=$3
  shift 3
  # The numbers of -I already leave out the slurm tests; ctest 3.25 combines -I with -LE wrongly
  # (numbers above the count of tests left by the label filter select nothing).
  local labels=(-LE slurm)
  [ "$option" = -I ] && labels=()
  cmake --build "$build" -j"$jobs" --target "$@" >"$log" 2>&1 || return 2
  (cd "$build" && ctest "$option" "$value" "${labels[@]}" --no-tests=error -j"$jobs" \
    --timeout 300) >>"$log" 2>&1 || return 1
  return 0
}

# Unmutated, every selected test must pass: otherwise a kill would mean nothing. The tests are
# run by number (the union of each regex's tests): one regex joining them all would pass the
# 10 parentheses that CMake's regular expressions allow.
all_targets=$(printf '%s\n' "${targets[@]}" | tr ' ' '\n' | sort -u | tr '\n' ' ')
echo "mutants: building the scratch copy in $build and running the tests unmutated"
# shellcheck disable=SC2086
cmake --build "$build" -j"$jobs" --target $all_targets >"$work/baseline-build.log" 2>&1 ||
  { tail -n 40 "$work/baseline-build.log"; echo "mutants: the unmutated build fails" >&2; exit 2; }
test_numbers() {  # regex: the numbers of the (non-slurm) tests it selects, one a line
  (cd "$build" && ctest -N -R "$1" -LE slurm) | sed -n 's/^ *Test *#\([0-9]*\):.*/\1/p'
}
numbers=""
for i in "${!ids[@]}"; do  # a regex selecting nothing would count as a kill: refused
  these=$(test_numbers "${regexes[$i]}")
  [ -n "$these" ] || { echo "mutants.txt: ${ids[$i]}: no test matches '${regexes[$i]}'" >&2; exit 2; }
  numbers+="$these"$'\n'
done
numbers=$(printf '%s' "$numbers" | sort -n -u | tr '\n' ',')
# shellcheck disable=SC2086
if ! build_and_test "$work/baseline.log" -I "0,0,0,${numbers%,}" $all_targets; then
  tail -n 40 "$work/baseline.log"
  echo "mutants: the unmutated tests fail (log: $work/baseline.log)" >&2
  exit 2
fi

apply() {  # file from to: replaces the one line holding `from`; fails unless found exactly once
  python3 - "$@" <<'EOF'
import sys
path, old, new = sys.argv[1:4]
text = open(path).read()
if text.count(old) != 1:
    sys.exit(1)
open(path, "w").write(text.replace(old, new))
EOF
}

# One row per mutant; a killed one names (up to two of) the tests that failed.
printf '%-28s %-50s %-9s %7s  %s\n' "mutant" "file" "result" "seconds" "killed by"
bad=0 killed=0 survived=0
for i in "${!ids[@]}"; do
  id=${ids[$i]} file=${files[$i]} by=""
  log="$work/$id.log"
  start=$SECONDS
  cp "$src/$file" "$work/original"
  if ! apply "$src/$file" "${froms[$i]}" "${tos[$i]}"; then
    result="stale"  # the line is gone or not unique: update mutants.txt
    bad=1
  else
    set +e
    # shellcheck disable=SC2086
    build_and_test "$log" -R "${regexes[$i]}" ${targets[$i]}
    status=$?
    set -e
    case $status in
      0) result="SURVIVED" survived=$((survived + 1)) bad=1 ;;
      1)
        result="killed" killed=$((killed + 1))
        by=$(sed -n 's/^[[:space:]]*[0-9]* - \(.*\) ([A-Za-z ]*)$/\1/p' "$log" | head -n 2 | paste -sd ' ')
        ;;
      *) result="no-build" bad=1 ;;
    esac
  fi
  cp "$work/original" "$src/$file"  # a new time stamp: the next build recompiles it
  touch "$src/$file"
  printf '%-28s %-50s %-9s %7d  %s\n' "$id" "$file" "$result" $((SECONDS - start)) "$by"
done
echo "mutants: ${#ids[@]} tried, $killed killed, $survived survived (logs in $work)"
exit $bad

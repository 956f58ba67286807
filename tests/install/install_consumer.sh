#!/usr/bin/env bash
# install_consumer: pantopt as a user gets it. Installs the current build into a temporary prefix
# (then moves the prefix, so the package must be relocatable), checks what was installed, builds
# tests/install/consumer (find_package(pantopt) + pantopt::doe: a Kriging fit and its prediction,
# an Ipopt solve) against it, and runs the INSTALLED pantopt on a copy of the paper's campaign in a
# folder outside the source tree with PANTOPT_DATA_DIR unset: it must exit 0 and report
# "verified": true, finding its data in <prefix>/share/pantopt. Temporary folders are removed.
#
#   install_consumer.sh BUILD_DIR SOURCE_DIR VERSION CMAKE PYTHON3 [CXX_COMPILER]
set -euo pipefail

build_dir=$1 source_dir=$2 version=$3 cmake=$4 python=$5 cxx=${6:-}
fail() { echo "install_consumer: FAILED: $*" >&2; exit 1; }
step() { echo "install_consumer: [$((SECONDS))s] $*"; }

scratch=$(mktemp -d "${TMPDIR:-/tmp}/pantopt-install-consumer.XXXXXX")
scratch=$(cd "$scratch" && pwd -P)  # as /proc/self/exe will name it
trap 'rm -rf "$scratch"' EXIT
case "$scratch/" in "$source_dir"/*) fail "scratch folder $scratch is inside the source tree" ;; esac

step "cmake --install $build_dir --prefix $scratch/staged"
"$cmake" --install "$build_dir" --prefix "$scratch/staged" >"$scratch/install.log" ||
  { cat "$scratch/install.log"; fail "cmake --install"; }
mv "$scratch/staged" "$scratch/prefix"
prefix=$scratch/prefix

step "checking the installed files"
for f in bin/pantopt include/pantopt/core/version.hpp include/pantopt/surrogate/builder.hpp \
         include/pantopt/doe/design.hpp share/pantopt/campaigns/paper-350.toml \
         share/pantopt/models/reduced-350.toml lib/cmake/pantopt/pantoptConfig.cmake \
         lib/cmake/pantopt/pantoptConfigVersion.cmake; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
for layer in core pantograph surrogate optimize doe app; do
  [ -f "$prefix/lib/libpantopt_$layer.a" ] || fail "lib/libpantopt_$layer.a is not installed"
done
for internal in surrogate/detail surrogate/kriging optimize/detail core/store core/process \
                pantograph/kinematics_impl.hpp; do
  [ ! -e "$prefix/include/pantopt/$internal" ] || fail "internal header(s) $internal installed"
done
# Every pantopt header an installed header includes is installed too (no public header leans on
# an internal one).
while IFS= read -r line; do
  header=${line#*:} file=${line%%:*}
  [ -f "$prefix/include/$header" ] || fail "${file#"$prefix/"} includes $header, not installed"
done < <(grep -rEo '^[[:space:]]*#[[:space:]]*include[[:space:]]*"pantopt/[^"]+"' \
           "$prefix/include/pantopt" | sed -E 's/:[^"]*"([^"]+)"$/:\1/')
grep -q "\"$version\"" "$prefix/include/pantopt/core/version.hpp" ||
  fail "include/pantopt/core/version.hpp does not say $version"

step "configuring and building the consumer project"
consumer_build=$scratch/consumer-build
configure=("$cmake" -S "$source_dir/tests/install/consumer" -B "$consumer_build"
           -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
           -DPANTOPT_WANTED_VERSION="$version")
[ -n "$cxx" ] && configure+=(-DCMAKE_CXX_COMPILER="$cxx")
"${configure[@]}" >"$scratch/consumer-configure.log" 2>&1 ||
  { cat "$scratch/consumer-configure.log"; fail "configuring the consumer"; }
grep "pantopt $version in $prefix/lib/cmake/pantopt" "$scratch/consumer-configure.log" ||
  { cat "$scratch/consumer-configure.log"; fail "the consumer did not find the installed pantopt"; }
"$cmake" --build "$consumer_build" >"$scratch/consumer-build.log" 2>&1 ||
  { cat "$scratch/consumer-build.log"; fail "building the consumer"; }

step "running the consumer"
"$consumer_build/consumer" || fail "the consumer's checks"
# The data folder, as the library finds it: beside an installed executable, share/pantopt; from
# elsewhere (here the consumer's build folder), the source tree's data/ compiled in.
cp "$consumer_build/consumer" "$prefix/bin/pantopt-consumer"
found=$(env -u PANTOPT_DATA_DIR "$prefix/bin/pantopt-consumer" --data-dir)
[ "$found" = "$prefix/share/pantopt" ] || fail "installed: data folder $found, not $prefix/share/pantopt"
found=$(env -u PANTOPT_DATA_DIR "$consumer_build/consumer" --data-dir)
[ "$found" = "$source_dir/data" ] || fail "not installed: data folder $found, not $source_dir/data"
found=$(env PANTOPT_DATA_DIR=/elsewhere "$prefix/bin/pantopt-consumer" --data-dir)
[ "$found" = /elsewhere ] || fail "PANTOPT_DATA_DIR=/elsewhere: data folder $found"

step "running the installed pantopt on paper-350.toml outside the source tree"
out=$(env -u PANTOPT_DATA_DIR "$prefix/bin/pantopt" --version)
[ "$out" = "pantopt $version" ] || fail "pantopt --version printed '$out', not 'pantopt $version'"
run_dir=$scratch/run
mkdir "$run_dir"
cp "$source_dir/data/campaigns/paper-350.toml" "$run_dir/"
status=0
(cd "$run_dir" && env -u PANTOPT_DATA_DIR "$prefix/bin/pantopt" run paper-350.toml --json \
   >result.json 2>run.err) || status=$?
[ "$status" -eq 0 ] || { cat "$run_dir/run.err"; fail "pantopt run exited $status"; }
"$python" - "$run_dir/result.json" <<'PY' || { cat "$run_dir/result.json"; fail "not verified"; }
import json, sys
result = json.load(open(sys.argv[1]))
print(f"install_consumer: verified {result.get('verified')}, angle {result.get('angle_deg')} deg, "
      f"{result.get('evaluations')} evaluations")
sys.exit(0 if result.get("verified") is True else 1)
PY
grep -Eq '"verified": *true' "$run_dir/result.json" || fail 'no "verified": true in the JSON'
# ... and it was the installed data it used: without it, the installed pantopt does not fall back
# to the source tree's data/ (the model parameters it misses are named under share/pantopt).
mv "$prefix/share/pantopt/models" "$scratch/models-away"
status=0
(cd "$run_dir" && env -u PANTOPT_DATA_DIR "$prefix/bin/pantopt" eval --angle 0 \
   --direction downstream --speed 350 --json >/dev/null 2>eval.err) || status=$?
[ "$status" -ne 0 ] || fail "with share/pantopt/models moved away, pantopt eval still ran"
grep -q "$prefix/share/pantopt/models/reduced-350.toml" "$run_dir/eval.err" ||
  { cat "$run_dir/eval.err"; fail "the missing model parameters are not named in share/pantopt"; }
step "ok"

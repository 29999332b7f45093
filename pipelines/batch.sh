#!/usr/bin/env bash
# Runs the pipeline on several models on one machine, JOBS at a time (default 2), each in its own
# make process. Extra VAR=value arguments are passed to every run.
#   pipelines/batch.sh fandisk block beetle QUADS=2000
#   pipelines/batch.sh path/a.obj path/b.stl            # files are run with INPUT=
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-2}
models=() vars=()
for a in "$@"; do
  if [[ $a == *=* ]]; then vars+=("$a"); else models+=("$a"); fi
done
[ ${#models[@]} -gt 0 ] || { echo "usage: pipelines/batch.sh MODEL|FILE... [VAR=value...]" >&2; exit 2; }
make -f Makefile.pipeline build >/dev/null
mkdir -p out/logs
run_one() {
  local m=$1; shift
  local name args
  if [ -f "$m" ]; then name=$(basename "${m%.*}"); args=("INPUT=$m"); else name=$m; args=("MODEL=$m"); fi
  if make -f Makefile.pipeline "${args[@]}" "$@" >"out/logs/$name.log" 2>&1; then
    echo "batch: $name ok"
  else
    echo "batch: $name FAILED (out/logs/$name.log)"; return 1
  fi
}
export -f run_one
printf '%s\n' "${models[@]}" | xargs -P "$JOBS" -I{} bash -c 'run_one "$@"' _ {} "${vars[@]}"

#!/usr/bin/env bash
# Run each fuzz target for $1 seconds (default 600), one at a time, at low priority on one
# core; a finding stops its target and is kept in fuzz/artifacts/TARGET/. Prints one line per
# target: runs, seconds, and whether it found something.
set -uo pipefail
cd "$(dirname "$0")"
secs=${1:-600}
shift || true
targets=${*:-urscript rtde scenario robot script xml yaml}
for t in $targets; do
  mkdir -p corpus/$t artifacts/$t
  start=$(date +%s)
  RUSTC_BOOTSTRAP=1 nice -n 15 cargo fuzz run -O -s none "$t" corpus/$t -- \
    -max_total_time="$secs" -rss_limit_mb=2048 -timeout=10 \
    -artifact_prefix=artifacts/$t/ > "logs-$t.txt" 2>&1
  rc=$?
  # libFuzzer's last line: "Done N runs in S second(s)".
  runs=$(grep -o "Done [0-9]* runs" "logs-$t.txt" | grep -o "[0-9]*" | tail -1)
  echo "$t: exit $rc, ${runs:-0} runs in $(( $(date +%s) - start )) s"
done

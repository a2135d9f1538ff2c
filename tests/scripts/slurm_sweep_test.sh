#!/usr/bin/env bash
# scripts/slurm-sweep without Slurm: a two-job study emitted with --emit-jobs, each array task
# run by setting SLURM_ARRAY_TASK_ID as Slurm does; the merge sees exactly the jobs run.
set -euo pipefail
slammot="$1"
repo="$2"
work="$3"
rm -rf "$work" && mkdir -p "$work"
cat > "$work/study.yaml" <<YAML
scenario: smoke
methods: conf
frames: 4
seeds: [1]
curve_axis: gap_length
axes:
  - {name: gap_length, flag: --gap-length, values: [0, 2]}
YAML
"$slammot" sweep "$work/study.yaml" --emit-jobs "$work/jobs.txt" --out "$work/sweep" > /dev/null
[ "$(wc -l < "$work/jobs.txt")" -eq 2 ] || { echo "expected 2 jobs"; exit 1; }

fail() { echo "FAIL: $*"; exit 1; }
SLURM_ARRAY_TASK_ID=2 "$repo/scripts/slurm-sweep" "$work/jobs.txt" > "$work/task2.log"
[ -f "$work/sweep/job-0002/results.json" ] || fail "task 2 wrote no job-0002/results.json"
[ ! -f "$work/sweep/job-0001/results.json" ] || fail "task 2 also ran job 1"
if "$slammot" sweep --merge "$work/sweep" > "$work/merge1.log" 2>&1; then fail "merge passed with job 1 missing"; fi
grep -q "job-0001" "$work/merge1.log" || fail "merge did not name the missing job: $(cat "$work/merge1.log")"

for bad in 0 3 x ""; do
  set +e
  SLURM_ARRAY_TASK_ID="$bad" "$repo/scripts/slurm-sweep" "$work/jobs.txt" > /dev/null 2> "$work/bad.log"
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "task id '$bad' exited $rc, expected 2"
  grep -q "slurm-sweep:" "$work/bad.log" || fail "task id '$bad': no message"
done

SLURM_ARRAY_TASK_ID=1 "$repo/scripts/slurm-sweep" "$work/jobs.txt" > "$work/task1.log"
"$slammot" sweep --merge "$work/sweep" > "$work/merge2.log" 2>&1 || fail "merge of both jobs: $(cat "$work/merge2.log")"
echo "slurm-sweep: both array tasks ran their line; merge complete"

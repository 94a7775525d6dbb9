#!/bin/sh
# Runs the tracker on every MOT15 det.txt (detections only) and scores it with py-motmetrics.
# usage: tools/eval_tracker.sh OUT_DIR [-Dtracker.key=value ...]     (run from the project root)
# e.g.   tools/eval_tracker.sh target/eval/paper -Dtracker.method=paper
set -e
out=${1:?usage: tools/eval_tracker.sh OUT_DIR [-Dtracker.key=value ...]}
shift
mot_root=${MOT_ROOT:-../shared/mot15/train}
nice -n 10 mvn -q -B test -Dtest=TrackerAccuracyIT -Dtracker.eval.out="$out" -Dmot.root="$mot_root" "$@"
nice -n 10 python3 tools/score_mot.py "$mot_root" "$out" --csv "$out/summary.csv"

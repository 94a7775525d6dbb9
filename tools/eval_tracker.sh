#!/bin/sh
# Runs the tracker on every MOT15 det.txt (detections only) and scores it with the Java scorer
# (org.visitortracker.metrics, equal to py-motmetrics/TrackEval): all sequences, then the tuning half A
# and the check half B of docs/tracker.md.
# usage: tools/eval_tracker.sh OUT_DIR [-Dtracker.key=value ...]     (run from the project root)
# e.g.   tools/eval_tracker.sh target/eval/paper -Dtracker.method=paper
set -e
out=${1:?usage: tools/eval_tracker.sh OUT_DIR [-Dtracker.key=value ...]}
shift
mot_root=${MOT_ROOT:-../shared/mot15/train}
nice -n 10 mvn -q -B test -Dtest=TrackerAccuracyIT -Dtracker.eval.out="$out" -Dmot.root="$mot_root" "$@"
score() { nice -n 10 bin/visitor-tracker score --mot-root "$mot_root" --results-dir "$1" 2>/dev/null; }
score "$out" | tee "$out/summary.txt"
for half in A:PETS09-S2L1,TUD-Campus,ETH-Pedcross2,KITTI-17 B:TUD-Stadtmitte,ETH-Sunnyday,ADL-Rundle-8; do
  name=${half%%:*}
  rm -rf "$out/half$name" && mkdir -p "$out/half$name"
  for s in $(echo "${half#*:}" | tr , ' '); do cp "$out/$s.txt" "$out/half$name/"; done
  echo "half $name:"; score "$out/half$name" | tail -1
done

#!/usr/bin/env python3
"""Score MOT results against MOT15 ground truth with py-motmetrics (1.4.0), CLEAR-MOT + IDF1.

Usage: tools/score_mot.py GT_ROOT RESULTS_DIR [--csv OUT.csv]
GT_ROOT holds <SEQ>/gt/gt.txt; RESULTS_DIR holds <SEQ>.txt. Every sequence that has both is scored,
plus an OVERALL row (motmetrics' generate_overall). gt rows with conf 0 are ignored
(min_confidence=1), matching is IoU with distance threshold 0.5, as MOTChallenge does.
"""
import argparse
import glob
import os
import sys

import numpy as np

# motmetrics 1.4.0 still calls np.asfarray, which NumPy 2.0 removed; same meaning as below.
if not hasattr(np, 'asfarray'):
    np.asfarray = lambda a, dtype=np.float64: np.asarray(a, dtype=dtype)

import motmetrics as mm  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('gt_root')
    ap.add_argument('results')
    ap.add_argument('--csv')
    a = ap.parse_args()
    accs, names = [], []
    for gt_file in sorted(glob.glob(os.path.join(a.gt_root, '*', 'gt', 'gt.txt'))):
        seq = gt_file.split(os.sep)[-3]
        res = os.path.join(a.results, seq + '.txt')
        if not os.path.exists(res):
            continue
        gt = mm.io.loadtxt(gt_file, fmt='mot15-2D', min_confidence=1)
        ts = mm.io.loadtxt(res, fmt='mot15-2D')
        accs.append(mm.utils.compare_to_groundtruth(gt, ts, 'iou', distth=0.5))
        names.append(seq)
    if not accs:
        sys.exit('no results matching ground truth in ' + a.results)
    mh = mm.metrics.create()
    summary = mh.compute_many(accs, names=names, metrics=['mota', 'idf1', 'num_switches'],
                              generate_overall=True)
    print(summary.to_string(float_format=lambda v: '%.3f' % v))
    if a.csv:
        summary.to_csv(a.csv)


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""Identity oracle: how much IDF1 perfect re-identification of a tracker's fragments would give.

Each track of RESULTS_DIR/<SEQ>.txt is relabelled with the true person (gt id, conf-1 boxes) it covers
most often at IoU >= 0.5; rows of a track that covers nobody, or that would give a person two boxes in
one frame, keep an id of their own. Nothing is split: a track that covers two people keeps its error.
Score the output with `bin/visitor-tracker score --mot-root MOT_ROOT --results-dir OUT_DIR`.

usage: tools/identity_oracle.py RESULTS_DIR OUT_DIR [MOT_ROOT]   (MOT_ROOT default ../shared/mot15/train)
A measuring aid (docs/tracker.md, weak points); never part of the product.
"""
import collections
import os
import sys

import numpy as np


def iou(b, boxes):
    x1 = np.maximum(b[0], boxes[:, 0]); y1 = np.maximum(b[1], boxes[:, 1])
    x2 = np.minimum(b[0] + b[2], boxes[:, 0] + boxes[:, 2]); y2 = np.minimum(b[1] + b[3], boxes[:, 1] + boxes[:, 3])
    inter = np.clip(x2 - x1, 0, None) * np.clip(y2 - y1, 0, None)
    return inter / (b[2] * b[3] + boxes[:, 2] * boxes[:, 3] - inter)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    res, out_dir = sys.argv[1], sys.argv[2]
    root = sys.argv[3] if len(sys.argv) > 3 else '../shared/mot15/train'
    os.makedirs(out_dir, exist_ok=True)
    for name in sorted(os.listdir(res)):
        seq = name[:-4]
        gt_file = os.path.join(root, seq, 'gt', 'gt.txt')
        if not name.endswith('.txt') or not os.path.isfile(gt_file):
            continue
        gt = np.loadtxt(gt_file, delimiter=',', ndmin=2)
        gt = gt[gt[:, 6] != 0]
        rows = np.loadtxt(os.path.join(res, name), delimiter=',', ndmin=2)
        by_frame = collections.defaultdict(list)
        for g in gt:
            by_frame[int(g[0])].append(g)
        votes = collections.defaultdict(collections.Counter)
        for r in rows:
            g = np.array(by_frame.get(int(r[0]), []))
            if len(g):
                i = iou(r[2:6], g[:, 2:6]); k = i.argmax()
                if i[k] >= 0.5:
                    votes[int(r[1])][int(g[k, 1])] += 1
        label = {t: c.most_common(1)[0][0] for t, c in votes.items()}
        own = int(max(rows[:, 1].max(), gt[:, 1].max())) + 1
        used = collections.defaultdict(set)
        out = rows[:, :7].copy()
        for r in out:
            t, f = int(r[1]), int(r[0])
            if t in label and f not in used[label[t]]:
                r[1] = label[t]; used[label[t]].add(f)
            else:
                r[1] = own + t
        np.savetxt(os.path.join(out_dir, name), out, fmt='%d,%d,%.2f,%.2f,%.2f,%.2f,%.4f')


if __name__ == '__main__':
    main()

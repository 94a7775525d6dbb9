#!/usr/bin/env python3
"""Re-implementation of the SORT tracker (Bewley et al., "Simple Online and Realtime Tracking", ICIP 2016)
used only to produce third-party-style tracker output for the scorer's parity fixtures.

Written for this project from the published algorithm (no code copied): a constant-velocity Kalman
filter per track on the state [cx, cy, area, aspect, vcx, vcy, varea] (filterpy), detection-to-track
association by IoU with an optimal assignment (lap.lapjv), tracks reported once they have `min_hits`
consecutive hits (or during the first `min_hits` frames) and dropped after `max_age` frames unmatched.
Noise settings and output format follow the SORT paper's reference release so the output is what the
public SORT produces with its defaults (max_age=1, min_hits=3, iou_threshold=0.3).

Usage: python3 tools/sort_reference.py DET_TXT OUT_TXT [--max-age 1] [--min-hits 3] [--iou-threshold 0.3]
"""
import argparse

import lap
import numpy as np
from filterpy.kalman import KalmanFilter


def box_to_state(b):
    """[x1, y1, x2, y2] -> column [cx, cy, area, aspect]."""
    w, h = b[2] - b[0], b[3] - b[1]
    return np.array([b[0] + w / 2.0, b[1] + h / 2.0, w * h, w / float(h)]).reshape(4, 1)


def state_to_box(x):
    """Kalman state -> [x1, y1, x2, y2]."""
    w = np.sqrt(x[2, 0] * x[3, 0])
    h = x[2, 0] / w
    return np.array([x[0, 0] - w / 2.0, x[1, 0] - h / 2.0, x[0, 0] + w / 2.0, x[1, 0] + h / 2.0])


def pairwise_iou(a, b):
    """IoU of every box in a (N x 4, corners) with every box in b (M x 4)."""
    lt = np.maximum(a[:, None, :2], b[None, :, :2])
    rb = np.minimum(a[:, None, 2:4], b[None, :, 2:4])
    wh = np.clip(rb - lt, 0.0, None)
    inter = wh[..., 0] * wh[..., 1]
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    return inter / (area_a[:, None] + area_b[None, :] - inter)


class Track:
    next_id = 0

    def __init__(self, box):
        kf = KalmanFilter(dim_x=7, dim_z=4)
        kf.F = np.eye(7)
        kf.F[0, 4] = kf.F[1, 5] = kf.F[2, 6] = 1.0
        kf.H = np.zeros((4, 7))
        kf.H[:4, :4] = np.eye(4)
        kf.R[2:, 2:] *= 10.0
        kf.P[4:, 4:] *= 1000.0  # velocities are unobserved at birth
        kf.P *= 10.0
        kf.Q[-1, -1] *= 0.01
        kf.Q[4:, 4:] *= 0.01
        kf.x[:4] = box_to_state(box)
        self.kf = kf
        self.id = Track.next_id
        Track.next_id += 1
        self.since_update = 0
        self.hit_streak = 0

    def predict(self):
        if self.kf.x[6, 0] + self.kf.x[2, 0] <= 0:  # keep the predicted area positive
            self.kf.x[6, 0] = 0.0
        self.kf.predict()
        if self.since_update > 0:
            self.hit_streak = 0
        self.since_update += 1
        return state_to_box(self.kf.x)

    def correct(self, box):
        self.since_update = 0
        self.hit_streak += 1
        self.kf.update(box_to_state(box))


def associate(dets, preds, iou_threshold):
    """Returns (matches [(det, track)], unmatched det indices, unmatched track indices)."""
    if len(preds) == 0 or len(dets) == 0:
        return [], list(range(len(dets))), list(range(len(preds)))
    iou = pairwise_iou(dets, preds)
    above = iou > iou_threshold
    if above.sum(1).max() == 1 and above.sum(0).max() == 1:
        pairs = list(zip(*np.nonzero(above)))
    else:
        _, row_to_col, _ = lap.lapjv(-iou, extend_cost=True)
        pairs = [(d, t) for d, t in enumerate(row_to_col) if t >= 0]
    matches = [(d, t) for d, t in pairs if iou[d, t] >= iou_threshold]
    md = {d for d, _ in matches}
    mt = {t for _, t in matches}
    return matches, [d for d in range(len(dets)) if d not in md], [t for t in range(len(preds)) if t not in mt]


class SortTracker:
    def __init__(self, max_age=1, min_hits=3, iou_threshold=0.3):
        self.max_age, self.min_hits, self.iou_threshold = max_age, min_hits, iou_threshold
        self.tracks = []
        self.frame_count = 0

    def step(self, dets):
        """dets: N x 4 corner boxes of one frame; returns [(id, box)] to report for this frame."""
        self.frame_count += 1
        preds = [t.predict() for t in self.tracks]
        keep = [i for i, p in enumerate(preds) if not np.any(np.isnan(p))]
        self.tracks = [self.tracks[i] for i in keep]
        preds = np.array([preds[i] for i in keep]).reshape(-1, 4)
        matches, new_dets, _ = associate(dets, preds, self.iou_threshold)
        for d, t in matches:
            self.tracks[t].correct(dets[d])
        for d in new_dets:
            self.tracks.append(Track(dets[d]))
        out = []
        alive = []
        # newest tracks first, as the reference release reports them
        for trk in reversed(self.tracks):
            if trk.since_update < 1 and (trk.hit_streak >= self.min_hits or self.frame_count <= self.min_hits):
                out.append((trk.id + 1, state_to_box(trk.kf.x)))
            if trk.since_update <= self.max_age:
                alive.append(trk)
        self.tracks = list(reversed(alive))
        return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('det')
    ap.add_argument('out')
    ap.add_argument('--max-age', type=int, default=1)
    ap.add_argument('--min-hits', type=int, default=3)
    ap.add_argument('--iou-threshold', type=float, default=0.3)
    a = ap.parse_args()
    Track.next_id = 0
    rows = np.loadtxt(a.det, delimiter=',', ndmin=2)
    tracker = SortTracker(a.max_age, a.min_hits, a.iou_threshold)
    with open(a.out, 'w') as f:
        for frame in range(1, int(rows[:, 0].max()) + 1):
            d = rows[rows[:, 0] == frame, 2:6].copy()
            d[:, 2:4] += d[:, 0:2]
            for tid, b in tracker.step(d):
                f.write('%d,%d,%.2f,%.2f,%.2f,%.2f,1,-1,-1,-1\n' % (frame, tid, b[0], b[1], b[2] - b[0], b[3] - b[1]))


if __name__ == '__main__':
    main()

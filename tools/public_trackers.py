#!/usr/bin/env python3
"""Runs two public trackers, as published on PyPI, on MOTChallenge det.txt boxes (no frames), for the
side-by-side tables of docs/tracker.md. A measuring aid, never part of the product.

  norfair    norfair 2.3.0 (Tryolabs), with the parameters of its own MOTChallenge demo
             (demos/motmetrics4norfair: distance "iou_opt", called "iou" since norfair 2.2, distance_threshold 0.9, detection_threshold 0.5,
             hit_counter_max 8, pointwise_hit_counter_max 3, FilterPyKalmanFilterFactory). The demo's
             camera-motion estimator needs frames and is left out, as every det-only run here does.
             Rows: every object norfair returns for the frame (it reports coasting objects too); corners
             that crossed are swapped back.
  bytetrack  ByteTrack (Zhang et al. 2022) as packaged by roboflow supervision 0.26.1 (`sv.ByteTrack`; 0.31
             no longer ships it), its defaults (track_activation_threshold 0.25, lost_track_buffer
             30, minimum_matching_threshold 0.8, minimum_consecutive_frames 1) and frame_rate from seqinfo.ini.
             Rows: the detections supervision returns with a tracker id (its own rule), boxes as detected.

The two packages pin incompatible numpy versions, so each gets its own virtual environment (anywhere;
under target/ they go with `mvn clean`). From the project root:
  python3 -m venv target/venv-norfair && target/venv-norfair/bin/pip install norfair==2.3.0
  python3 -m venv target/venv-bytetrack && target/venv-bytetrack/bin/pip install supervision==0.26.1
usage: target/venv-norfair/bin/python tools/public_trackers.py norfair     MOT_ROOT OUT_DIR
       target/venv-bytetrack/bin/python tools/public_trackers.py bytetrack MOT_ROOT OUT_DIR [--activation 0.25]
       (--activation: supervision's track_activation_threshold, ByteTrack's track_thresh: 0.25 in
       supervision, 0.5 in ByteTrack's demo script, 0.6 in its MOTChallenge evaluation script tools/track.py)
then   bin/visitor-tracker score --mot-root MOT_ROOT --results-dir OUT_DIR
"""
import configparser
import os
import sys

import numpy as np


def sequence(root, name):
    info = configparser.ConfigParser()
    info.read(os.path.join(root, name, 'seqinfo.ini'))
    seq = info['Sequence']
    det = np.loadtxt(os.path.join(root, name, 'det', 'det.txt'), delimiter=',', ndmin=2)
    return int(seq['seqLength']), float(seq['frameRate']), det


def run_norfair(length, frame_rate, det):
    from norfair import Detection, Tracker
    from norfair.filter import FilterPyKalmanFilterFactory
    tracker = Tracker(distance_function='iou', distance_threshold=0.9, detection_threshold=0.5,
                      hit_counter_max=8, pointwise_hit_counter_max=3,
                      filter_factory=FilterPyKalmanFilterFactory())
    rows = []
    for f in range(1, length + 1):
        d = det[det[:, 0] == f]
        dets = [Detection(points=np.array([[x, y], [x + w, y + h]]), scores=np.array([s, s]))
                for x, y, w, h, s in d[:, 2:7]]
        for obj in tracker.update(detections=dets):
            # the two corners are filtered as independent points and may cross (about 1 row in 1000):
            # written as the box they span, which is what an IoU of the raw corners would mean
            (xa, ya), (xb, yb) = obj.estimate
            x1, x2, y1, y2 = min(xa, xb), max(xa, xb), min(ya, yb), max(ya, yb)
            rows.append((f, obj.id, x1, y1, x2 - x1, y2 - y1))
    return rows


def run_bytetrack(length, frame_rate, det):
    import supervision as sv
    tracker = sv.ByteTrack(frame_rate=int(round(frame_rate)), track_activation_threshold=ACTIVATION)
    rows = []
    for f in range(1, length + 1):
        d = det[det[:, 0] == f]
        xyxy = np.column_stack([d[:, 2], d[:, 3], d[:, 2] + d[:, 4], d[:, 3] + d[:, 5]]) if len(d) else np.zeros((0, 4))
        out = tracker.update_with_detections(sv.Detections(xyxy=xyxy.astype(np.float32),
                                                           confidence=d[:, 6].astype(np.float32),
                                                           class_id=np.zeros(len(d), dtype=int)))
        for (x1, y1, x2, y2), tid in zip(out.xyxy, out.tracker_id):
            rows.append((f, int(tid), x1, y1, x2 - x1, y2 - y1))
    return rows


ACTIVATION = 0.25


def main():
    global ACTIVATION
    if len(sys.argv) == 6 and sys.argv[4] == '--activation':
        ACTIVATION = float(sys.argv.pop(5))
        sys.argv.pop(4)
    if len(sys.argv) != 4 or sys.argv[1] not in ('norfair', 'bytetrack'):
        sys.exit(__doc__)
    run = run_norfair if sys.argv[1] == 'norfair' else run_bytetrack
    root, out = sys.argv[2], sys.argv[3]
    os.makedirs(out, exist_ok=True)
    for name in sorted(os.listdir(root)):
        if not os.path.isfile(os.path.join(root, name, 'det', 'det.txt')):
            continue
        rows = run(*sequence(root, name))
        with open(os.path.join(out, name + '.txt'), 'w') as fh:
            for f, i, x, y, w, h in rows:
                fh.write(f'{f},{i},{x:.2f},{y:.2f},{w:.2f},{h:.2f},1,-1,-1,-1\n')
        print(f'{name}: {len(rows)} rows, {len({r[1] for r in rows})} ids', file=sys.stderr)


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""How much of a det-only margin over SORT is luck: ours and SORT on randomly thinned det.txt boxes.

IDF1 on one sequence turns on a few crossings (docs/tracker.md, "How stable a per-sequence IDF1 is"), so
one run cannot say whether a margin of 0.08 or 0.10 is the tracker or the draw. For each seed this moves
every det.txt box by Gaussian noise of --jitter (default 0.02) times its height in position and size, and
drops it with probability --drop (default 0; gt untouched), then runs our tracker
(TrackerAccuracyIT, defaults or -D keys given after --) and SORT (tools/sort_reference.py, defaults) on the
same thinned boxes, scores both with our scorer, and prints MOTA / IDF1 of each and the margin, overall and
for the halves A and B of docs/tracker.md, then mean and standard deviation over the seeds.
--stride N keeps every N-th frame only (det.txt and gt, renumbered; seqinfo.ini's frame rate divided by N),
starting at frame 1 + (seed - 1) mod N: frame rates below the shared sequences' 7-30 fps. With --jitter 0
--seeds N the seeds are the N distinct subsamples.
--reverse plays every sequence backwards (frame k becomes seqLength + 1 - k in det.txt and gt): exactly the
same boxes, so the same detection quality, but an online tracker meets every crossing from the other side.
It is one more draw of the crossing decisions that is free of the selection of tuning on the forward run.
Seed 0 is the unperturbed det.txt (with --stride, the subsample from frame 1). A measuring aid, never part
of the product; the thinned copies are written under --work (default target/perturbation, relative to the project) and are derived from MOT15: do not commit them.

usage: tools/perturbation_study.py [--seeds 10] [--jitter 0.02] [--drop 0] [--stride 1] [--reverse] [--work DIR] [MOT_ROOT] [-- -Dtracker.key=value ...]
       (run from the project root after `mvn test-compile`; MOT_ROOT default ../shared/mot15/train)

--video-cache CACHE instead jitters the boxes of an AppearanceReplay cache of PETS09-S2L1 (our detector on
the demo video, with histograms; docs/tracker.md "Commands" makes one), keeps each box's histogram, replays
our tracker on every copy (-Dtracker.high-score=0.7 as the product, --fps 7) and prints MOTA / IDF1 / IDSW
per seed and their mean: how much of the video figure is one draw. SORT is not run there. With --stride N
(and --jitter 0 --seeds N) it keeps every N-th frame of the cache and of the gt instead and replays at
--fps / N: the tracker at a lower frame rate, on the boxes the detector found at the full rate.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys

import numpy as np

HALVES = {'A': ['PETS09-S2L1', 'TUD-Campus', 'ETH-Pedcross2', 'KITTI-17'],
          'B': ['TUD-Stadtmitte', 'ETH-Sunnyday', 'ADL-Rundle-8']}
HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def phase_of(seed, stride):
    """First frame (0-based) of seed's subsample: seeds 1..stride give the stride distinct subsamples."""
    return (seed - 1) % stride if seed else 0


def subsample(lines, stride, phase):
    """MOT rows of every stride-th frame from frame 1 + phase, renumbered 1, 2, 3..."""
    out = []
    for r in lines:
        f = r.split(',', 1)
        k = int(float(f[0])) - 1 - phase
        if k >= 0 and k % stride == 0:
            out.append(f'{k // stride + 1},{f[1]}')
    return out


def reverse(lines, length):
    """MOT rows with time reversed: frame k becomes length + 1 - k, rows sorted by the new frame."""
    rows = []
    for r in lines:
        f = r.split(',', 1)
        rows.append((length + 1 - int(float(f[0])), f[1]))
    rows.sort(key=lambda t: t[0])
    return [f'{k},{rest}' for k, rest in rows]


def thin(root, out, seed, drop, jitter, stride=1, backwards=False):
    """A copy of every gt sequence of root: each det.txt row kept with probability 1 - drop, and its
    position and size moved by Gaussian noise of jitter x its height (sd); scores untouched. With
    stride > 1, only every stride-th frame is kept (det.txt and gt alike, renumbered; frame rate and
    length in seqinfo.ini divided accordingly), starting at frame 1 + (seed - 1) mod stride."""
    rng = np.random.default_rng(seed)
    phase = phase_of(seed, stride)
    for name in sorted(os.listdir(root)):
        src = os.path.join(root, name)
        if not os.path.isfile(os.path.join(src, 'gt', 'gt.txt')):
            continue
        dst = os.path.join(out, name)
        os.makedirs(os.path.join(dst, 'det'), exist_ok=True)
        os.makedirs(os.path.join(dst, 'gt'), exist_ok=True)
        with open(os.path.join(src, 'seqinfo.ini')) as fh:
            info = fh.read().splitlines()
        with open(os.path.join(src, 'gt', 'gt.txt')) as fh:
            gt = fh.readlines()
        with open(os.path.join(src, 'det', 'det.txt')) as fh:
            rows = fh.readlines()
        if backwards:
            length = int(next(v for k, _, v in (l.partition('=') for l in info) if k == 'seqLength'))
            gt, rows = reverse(gt, length), reverse(rows, length)
        if stride > 1:
            gt, rows = subsample(gt, stride, phase), subsample(rows, stride, phase)
            for i, line in enumerate(info):
                key, _, value = line.partition('=')
                if key == 'frameRate':
                    info[i] = f'frameRate={float(value) / stride:g}'
                elif key == 'seqLength':
                    info[i] = f'seqLength={(int(value) - 1 - phase) // stride + 1}'
        with open(os.path.join(dst, 'seqinfo.ini'), 'w') as fh:
            fh.write('\n'.join(info) + '\n')
        with open(os.path.join(dst, 'gt', 'gt.txt'), 'w') as fh:
            fh.writelines(gt)
        keep = rng.random(len(rows)) >= drop if seed else np.ones(len(rows), bool)
        noise = rng.normal(0, jitter, (len(rows), 4)) if seed else np.zeros((len(rows), 4))
        with open(os.path.join(dst, 'det', 'det.txt'), 'w') as fh:
            for r, k, n in zip(rows, keep, noise):
                if not k:
                    continue
                f = r.strip().split(',')
                x, y, w, h = map(float, f[2:6])
                x, y = x + n[0] * h, y + n[1] * h
                w, h = max(1.0, w + n[2] * h), max(1.0, h + n[3] * h)
                fh.write(','.join(f[:2] + [f'{v:.2f}' for v in (x, y, w, h)] + f[6:]) + '\n')


def score(root, results):
    out = subprocess.run([os.path.join(HERE, 'bin', 'visitor-tracker'), 'score', '--json', '--mot-root', root,
                          '--results-dir', results], capture_output=True, text=True, check=True).stdout
    return json.loads(out)['OVERALL']


def split(results, work):
    """Folders of each half's result files (the scorer's OVERALL of a folder is the half's figure)."""
    dirs = {'all': results}
    for half, seqs in HALVES.items():
        d = os.path.join(work, 'half' + half)
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        for s in seqs:
            shutil.copy(os.path.join(results, s + '.txt'), d)
        dirs[half] = d
    return dirs


def jitter_cache(src, dst, seed, jitter):
    rng = np.random.default_rng(seed)
    with open(src) as fi, open(dst, 'w') as fo:
        for line in fi:
            if line.startswith('F ') or not seed:
                fo.write(line)
                continue
            t = line.rstrip('\n').split(' ')
            h = float(t[3])
            n = rng.normal(0, jitter, 4)
            box = [float(t[0]) + n[0] * h, float(t[1]) + n[1] * h, max(1.0, float(t[2]) + n[2] * h), max(1.0, h + n[3] * h)]
            fo.write(' '.join([repr(float(v)) for v in box] + t[4:]) + '\n')


def subsample_cache(src, dst, stride, phase):
    """An AppearanceReplay cache of every stride-th frame from frame 1 + phase, renumbered."""
    keep = False
    with open(src) as fi, open(dst, 'w') as fo:
        for line in fi:
            if line.startswith('F '):
                _, k, n = line.split()
                k = int(k) - 1 - phase
                keep = k >= 0 and k % stride == 0
                if keep:
                    fo.write(f'F {k // stride + 1} {n}\n')
            elif keep:
                fo.write(line)


def video_study(a, java_base, keys):
    if a.drop or a.reverse:
        raise SystemExit('--drop and --reverse are not supported with --video-cache')
    gt = os.path.join(a.mot_root, 'PETS09-S2L1', 'gt', 'gt.txt')
    os.makedirs(a.work, exist_ok=True)
    rows = []
    print('seed  MOTA    IDF1    IDSW')
    for seed in range(a.seeds + 1):
        cache, out = os.path.join(a.work, f'video{seed}.cache'), os.path.join(a.work, f'video{seed}.txt')
        src, seed_gt, fps = a.video_cache, gt, a.fps
        if a.stride > 1:
            phase = phase_of(seed, a.stride)
            src = os.path.join(a.work, f'video{seed}.thinned.cache')
            subsample_cache(a.video_cache, src, a.stride, phase)
            seed_gt, fps = os.path.join(a.work, f'video{seed}.gt.txt'), a.fps / a.stride
            with open(gt) as fi, open(seed_gt, 'w') as fo:
                fo.writelines(subsample(fi.readlines(), a.stride, phase))
        jitter_cache(src, cache, seed if a.jitter else 0, a.jitter)
        subprocess.run([*java_base, '-Dtracker.high-score=0.7', *keys, '-cp', java_base_cp(),
                        'org.visitortracker.core.track.AppearanceReplay', 'replay', cache, repr(fps), out],
                       check=True, capture_output=True, cwd=HERE)
        res = subprocess.run([os.path.join(HERE, 'bin', 'visitor-tracker'), 'score', '--json', '--gt', seed_gt, '--results', out],
                             capture_output=True, text=True, check=True).stdout
        m = json.loads(res)
        m = m if 'MOTA' in m else next(iter(m.values()))
        rows.append((seed, m['MOTA'], m['IDF1'], m['IDSW']))
        print(f'{seed:4d}  {m["MOTA"]:.4f}  {m["IDF1"]:.4f}  {m["IDSW"]}', flush=True)
    j = [r for r in rows if r[0] > 0]
    sd = (lambda x: statistics.stdev(x) if len(x) > 1 else float('nan'))
    print(f'\nover seeds 1..{a.seeds} (jitter {a.jitter}, stride {a.stride}): MOTA {statistics.mean(r[1] for r in j):.4f} '
          f'({sd([r[1] for r in j]):.4f})  IDF1 {statistics.mean(r[2] for r in j):.4f} '
          f'({sd([r[2] for r in j]):.4f}), IDF1 from {min(r[2] for r in j):.4f} to {max(r[2] for r in j):.4f}')


def java_base_cp():
    cp = open(os.path.join(HERE, 'target', 'classpath.txt')).read().strip()
    return f'{HERE}/target/classes:{HERE}/target/test-classes:{cp}'


def main():
    argv = sys.argv[1:]
    keys = argv[argv.index('--') + 1:] if '--' in argv else []
    argv = argv[:argv.index('--')] if '--' in argv else argv
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('mot_root', nargs='?', default='../shared/mot15/train')
    p.add_argument('--seeds', type=int, default=10)
    p.add_argument('--drop', type=float, default=0.0)
    p.add_argument('--jitter', type=float, default=0.02)
    p.add_argument('--reverse', action='store_true',
                   help='play every sequence backwards (det.txt and gt): the same boxes, other crossing decisions')
    p.add_argument('--stride', type=int, default=1,
                   help='keep every N-th frame only (a lower frame rate); the seed picks the first frame')
    p.add_argument('--work', default=os.path.join(HERE, 'target', 'perturbation'))
    p.add_argument('--video-cache')
    p.add_argument('--fps', type=float, default=7)
    a = p.parse_args(argv)
    if a.video_cache:
        return video_study(a, ['java', '-Djava.library.path=/usr/lib/jni'], keys)
    cp = open(os.path.join(HERE, 'target', 'classpath.txt')).read().strip()
    java = ['java', '-Djava.library.path=/usr/lib/jni', *keys, '-cp',
            f'{HERE}/target/classes:{HERE}/target/test-classes:{cp}', 'org.visitortracker.core.track.TrackerAccuracyIT']
    table = []
    print('seed  part  ours MOTA / IDF1   SORT MOTA / IDF1   margin MOTA / IDF1')
    for seed in range(a.seeds + 1):
        work = os.path.join(a.work, f'seed{seed}')
        shutil.rmtree(work, ignore_errors=True)
        root = os.path.join(work, 'mot')
        thin(a.mot_root, root, seed, a.drop, a.jitter, a.stride, a.reverse)
        ours, sort = os.path.join(work, 'ours'), os.path.join(work, 'sort')
        os.makedirs(sort)
        subprocess.run([*java, root, ours], check=True, capture_output=True, cwd=HERE)
        for name in sorted(os.listdir(root)):
            subprocess.run([sys.executable, os.path.join(HERE, 'tools', 'sort_reference.py'),
                            os.path.join(root, name, 'det', 'det.txt'), os.path.join(sort, name + '.txt')], check=True)
        o, s = split(ours, os.path.join(work, 'ours-halves')), split(sort, os.path.join(work, 'sort-halves'))
        for part in ('all', 'A', 'B'):
            mo, ms = score(root, o[part]), score(root, s[part])
            row = (seed, part, mo['MOTA'], mo['IDF1'], ms['MOTA'], ms['IDF1'])
            table.append(row)
            print(f'{seed:4d}  {part:4s}  {row[2]:.4f} / {row[3]:.4f}    {row[4]:.4f} / {row[5]:.4f}    '
                  f'{row[2] - row[4]:+.4f} / {row[3] - row[5]:+.4f}', flush=True)
    print(f'\nover seeds 1..{a.seeds} (drop {a.drop}, jitter {a.jitter}, stride {a.stride}, reverse {a.reverse}): mean (sd)')
    for part in ('all', 'A', 'B'):
        rows = [r for r in table if r[1] == part and r[0] > 0]
        dm = [r[2] - r[4] for r in rows]
        di = [r[3] - r[5] for r in rows]
        sd = (lambda x: statistics.stdev(x) if len(x) > 1 else float('nan'))
        print(f'{part:4s} ours {statistics.mean(r[2] for r in rows):.4f} / {statistics.mean(r[3] for r in rows):.4f}  '
              f'SORT {statistics.mean(r[4] for r in rows):.4f} / {statistics.mean(r[5] for r in rows):.4f}  '
              f'margin MOTA {statistics.mean(dm):+.4f} ({sd(dm):.4f})  IDF1 {statistics.mean(di):+.4f} ({sd(di):.4f})  '
              f'IDF1 margin >= 0.10 in {sum(d >= 0.10 for d in di)} of {len(di)}')


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""Leave-one-sequence-out estimate of the det-only margin over SORT on sequences not tuned on.

The defaults were chosen on tuning half A and checked on half B (docs/tracker.md). Half B is three
sequences, 69 % of its true boxes in one of them, so its margin mixes two things: how much the tuning
overfits, and how much room the particular sequences leave over SORT. This separates them. Our tracker
(TrackerAccuracyIT, det.txt boxes, no frames) runs once per configuration of a grid of the keys the
tuning chose; each run is scored per sequence. Then, for each of the sequences with gt in turn, the
configuration with the best MOTA + IDF1 on the *other* sequences (their counts summed, as the scorer's
OVERALL) is picked and its figures on the held-out sequence are kept. Summing the held-out counts gives
figures that no sequence was tuned on, to set beside SORT's (tools/sort_reference.py, defaults) on the
same boxes and beside the defaults' own.

usage: tools/loso_study.py [--work DIR] [--jobs 2] [MOT_ROOT] [--grid tracker.key=v1,v2 ...]
       (run from the project root after `mvn test-compile`; MOT_ROOT default ../shared/mot15/train;
       the default grid is 243 configurations, about 15 minutes on 2 cores)

A measuring aid, never part of the product; outputs under --work (default target/loso) are derived from
MOT15: do not commit them.
"""
import argparse
import concurrent.futures
import itertools
import json
import os
import subprocess
import sys

from perturbation_study import HALVES, HERE, java_base_cp

DEFAULT_GRID = ['tracker.max-age=2,3,4', 'tracker.min-hits=2,3,4', 'tracker.high-score=0.85,0.9,0.95',
                'tracker.search-seconds=1,2,3', 'tracker.search-gate=0.75,1.0,1.25']
DEFAULTS = {'tracker.max-age': '3', 'tracker.min-hits': '3', 'tracker.high-score': '0.9',
            'tracker.search-seconds': '2', 'tracker.search-gate': '1.0'}


def per_sequence(root, results):
    """The scorer's per-sequence counts: gt boxes, output rows, misses, false positives, switches, IDTP."""
    out = subprocess.run([os.path.join(HERE, 'bin', 'visitor-tracker'), 'score', '--json', '--mot-root', root,
                          '--results-dir', results], capture_output=True, text=True, check=True).stdout
    rows = {}
    for seq, m in json.loads(out).items():
        if seq == 'OVERALL':
            continue
        gt, pred = m['TP'] + m['FN'], m['TP'] + m['FP']
        rows[seq] = dict(gt=gt, pred=pred, fn=m['FN'], fp=m['FP'], idsw=m['IDSW'], idtp=round(m['IDR'] * gt))
    return rows


def combine(rows):
    """MOTA and IDF1 of several sequences together (counts summed, as the scorer's OVERALL)."""
    gt = sum(r['gt'] for r in rows)
    pred = sum(r['pred'] for r in rows)
    mota = 1 - sum(r['fn'] + r['fp'] + r['idsw'] for r in rows) / gt
    idf1 = 2 * sum(r['idtp'] for r in rows) / (gt + pred)
    return mota, idf1


def run_config(i, keys, root, work, classpath):
    # Named by its settings, so that another grid reuses the runs it shares with this one.
    out = os.path.join(work, '_'.join(f'{k.removeprefix("tracker.")}={v}' for k, v in keys) or 'defaults')
    if not os.path.isfile(os.path.join(out, 'done')):
        subprocess.run(['nice', '-n', '10', 'java', '-Djava.library.path=/usr/lib/jni', *[f'-D{k}={v}' for k, v in keys],
                        '-cp', classpath, 'org.visitortracker.core.track.TrackerAccuracyIT', root, out],
                       check=True, capture_output=True, cwd=HERE)
        open(os.path.join(out, 'done'), 'w').close()
    return i, per_sequence(root, out)


def main():
    argv = sys.argv[1:]
    grid_args = argv[argv.index('--grid') + 1:] if '--grid' in argv else DEFAULT_GRID
    argv = argv[:argv.index('--grid')] if '--grid' in argv else argv
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('mot_root', nargs='?', default='../shared/mot15/train')
    p.add_argument('--work', default=os.path.join(HERE, 'target', 'loso'))
    p.add_argument('--jobs', type=int, default=2)
    a = p.parse_args(argv)
    root = os.path.abspath(a.mot_root)
    os.makedirs(a.work, exist_ok=True)
    axes = [(g.split('=', 1)[0], g.split('=', 1)[1].split(',')) for g in grid_args]
    configs = [tuple(zip([k for k, _ in axes], values)) for values in itertools.product(*[v for _, v in axes])]
    classpath = java_base_cp()

    sort_dir = os.path.join(a.work, 'sort')
    os.makedirs(sort_dir, exist_ok=True)
    seqs = sorted(s for s in os.listdir(root) if os.path.isfile(os.path.join(root, s, 'gt', 'gt.txt')))
    for s in seqs:
        dst = os.path.join(sort_dir, s + '.txt')
        if not os.path.isfile(dst):
            subprocess.run([sys.executable, os.path.join(HERE, 'tools', 'sort_reference.py'),
                            os.path.join(root, s, 'det', 'det.txt'), dst], check=True)
    sort = per_sequence(root, sort_dir)

    results = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = [pool.submit(run_config, i, c, root, a.work, classpath) for i, c in enumerate(configs)]
        for n, f in enumerate(concurrent.futures.as_completed(futures), 1):
            i, rows = f.result()
            results[i] = rows
            if n % 20 == 0 or n == len(configs):
                print(f'{n}/{len(configs)} configurations run', file=sys.stderr, flush=True)

    def label(c):
        changed = [f'{k.removeprefix("tracker.")}={v}' for k, v in c if DEFAULTS.get(k) != v]
        return ', '.join(changed) or 'defaults'

    default_i = next((i for i, c in enumerate(configs) if all(DEFAULTS.get(k) == v for k, v in c)), None)
    held = {}
    print(f'{len(configs)} configurations of {", ".join(k for k, _ in axes)}; objective MOTA + IDF1 on the other sequences\n')
    print(f'{"held out":16s} {"picked on the other six":46s} {"held-out MOTA / IDF1":>21s} {"defaults":>15s} {"SORT":>15s}')
    for s in seqs:
        others = [o for o in seqs if o != s]
        best = max(results, key=lambda i: sum(combine([results[i][o] for o in others])))
        held[s] = results[best][s]
        d = combine([results[default_i][s]]) if default_i is not None else (float('nan'),) * 2
        h, so = combine([held[s]]), combine([sort[s]])
        print(f'{s:16s} {label(configs[best]):46s} {h[0]:10.3f} / {h[1]:.3f} {d[0]:7.3f} / {d[1]:.3f} {so[0]:7.3f} / {so[1]:.3f}')
    print()
    parts = {'all': seqs, **{k: [s for s in v if s in seqs] for k, v in HALVES.items()}}
    for part, members in parts.items():
        h = combine([held[s] for s in members])
        so = combine([sort[s] for s in members])
        line = f'{part:4s} held out {h[0]:.4f} / {h[1]:.4f}   SORT {so[0]:.4f} / {so[1]:.4f}   margin {h[0] - so[0]:+.4f} / {h[1] - so[1]:+.4f}'
        if default_i is not None:
            d = combine([results[default_i][s] for s in members])
            line += f'   (defaults {d[0]:.4f} / {d[1]:.4f}, margin {d[0] - so[0]:+.4f} / {d[1] - so[1]:+.4f})'
        print(line)
    best_all = max(results, key=lambda i: sum(combine([results[i][s] for s in seqs])))
    b = combine([results[best_all][s] for s in seqs])
    print(f'\nbest configuration on all {len(seqs)} (in-sample, the optimism of tuning on everything): '
          f'{label(configs[best_all])}: {b[0]:.4f} / {b[1]:.4f}')


if __name__ == '__main__':
    main()

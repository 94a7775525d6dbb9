#!/usr/bin/env python3
"""Expected scores for the Java scorer's parity tests, computed by the reference tools themselves.

CLEAR MOT and identity figures come from py-motmetrics 1.4.0, run exactly as its eval_motchallenge app
runs: gt loaded with min_confidence=1, results loaded as is, compare_to_groundtruth(gt, res, 'iou',
distth=0.5), MetricsHost.compute_many(..., generate_overall=True). py-motmetrics picks the first installed
LAP solver (lapsolver, lap, scipy, ...); the figures under "motmetrics" use scipy, its required dependency
and so the solver of a plain `pip install motmetrics`. Solvers only differ on exact ties; the figures with
every other installed solver are stored under "motmetrics_<solver>" to show where they differ.
HOTA comes from TrackEval's own pipeline: MotChallenge2DBox dataset with BENCHMARK=MOT15 (no class or
distractor preprocessing, gt rows with conf 0 removed) and metrics.HOTA, sequences combined by TrackEval.

Usage (from the repository root):
  python3 tools/parity_expected.py --mot-root ../shared/mot15/train \
      --results src/test/resources/parity/motmetrics --out src/test/resources/parity/motmetrics/expected.json

Every <SEQ>.txt in --results is scored against <mot-root>/<SEQ>/gt/gt.txt. Instead of --mot-root,
--sequences DIR takes our own flat test sequences (<SEQ>.gt.txt and <SEQ>.seqinfo.ini, see
src/test/resources/parity/*/sequences) and lays them out as a MOT root in a temporary folder.
"""
import argparse
import atexit
import configparser
import json
import os
import shutil
import sys
import tempfile

import numpy as np

# py-motmetrics 1.4.0 calls np.asfarray, removed in NumPy 2.0; this is that function's definition.
if not hasattr(np, 'asfarray'):
    np.asfarray = lambda a, dtype=float: np.asarray(a, dtype=dtype)

import motmetrics as mm  # noqa: E402
import trackeval  # noqa: E402

MM_METRICS = ['num_frames', 'num_objects', 'num_predictions', 'num_unique_objects', 'num_matches',
              'num_switches', 'num_false_positives', 'num_misses', 'num_detections', 'num_fragmentations',
              'mostly_tracked', 'partially_tracked', 'mostly_lost', 'num_transfer', 'num_ascend',
              'num_migrate', 'mota', 'motp', 'precision', 'recall', 'idtp', 'idfp', 'idfn', 'idp', 'idr',
              'idf1']


def py(v):
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, (np.floating, float)):
        return float(v)
    if isinstance(v, np.ndarray):
        return [py(x) for x in v.tolist()]
    return v


def run_motmetrics(mot_root, results_dir, seqs, solver):
    with mm.lap.set_default_solver(solver):
        return _run_motmetrics(mot_root, results_dir, seqs)


def _run_motmetrics(mot_root, results_dir, seqs):
    gts = {s: mm.io.loadtxt(os.path.join(mot_root, s, 'gt', 'gt.txt'), fmt='mot15-2D', min_confidence=1) for s in seqs}
    ts = {s: mm.io.loadtxt(os.path.join(results_dir, s + '.txt'), fmt='mot15-2D') for s in seqs}
    accs = [mm.utils.compare_to_groundtruth(gts[s], ts[s], 'iou', distth=0.5) for s in seqs]
    mh = mm.metrics.create()
    summary = mh.compute_many(accs, names=seqs, metrics=MM_METRICS, generate_overall=True)
    out = {}
    for name, row in summary.iterrows():
        out[name] = {m: py(row[m]) for m in MM_METRICS}
    return out


def run_trackeval(mot_root, results_dir, seqs):
    work = tempfile.mkdtemp(prefix='parity_te_')
    try:
        gt_fol = os.path.join(work, 'gt')
        trk_fol = os.path.join(work, 'trackers')
        seq_info = {}
        for s in seqs:
            os.makedirs(os.path.join(gt_fol, s, 'gt'))
            shutil.copy(os.path.join(mot_root, s, 'gt', 'gt.txt'), os.path.join(gt_fol, s, 'gt', 'gt.txt'))
            shutil.copy(os.path.join(mot_root, s, 'seqinfo.ini'), os.path.join(gt_fol, s, 'seqinfo.ini'))
            ini = configparser.ConfigParser()
            ini.read(os.path.join(mot_root, s, 'seqinfo.ini'))
            seq_info[s] = int(ini['Sequence']['seqLength'])
        os.makedirs(os.path.join(trk_fol, 'tracker', 'data'))
        for s in seqs:
            shutil.copy(os.path.join(results_dir, s + '.txt'), os.path.join(trk_fol, 'tracker', 'data', s + '.txt'))
        eval_cfg = trackeval.Evaluator.get_default_eval_config()
        eval_cfg.update({'USE_PARALLEL': False, 'PRINT_RESULTS': False, 'PRINT_CONFIG': False,
                         'TIME_PROGRESS': False, 'OUTPUT_SUMMARY': False, 'OUTPUT_DETAILED': False,
                         'PLOT_CURVES': False, 'LOG_ON_ERROR': None, 'DISPLAY_LESS_PROGRESS': True})
        ds_cfg = trackeval.datasets.MotChallenge2DBox.get_default_dataset_config()
        ds_cfg.update({'GT_FOLDER': gt_fol, 'TRACKERS_FOLDER': trk_fol, 'OUTPUT_FOLDER': os.path.join(work, 'out'),
                       'TRACKERS_TO_EVAL': ['tracker'], 'BENCHMARK': 'MOT15', 'SPLIT_TO_EVAL': 'train',
                       'SKIP_SPLIT_FOL': True, 'SEQ_INFO': seq_info, 'PRINT_CONFIG': False})
        evaluator = trackeval.Evaluator(eval_cfg)
        res, _ = evaluator.evaluate([trackeval.datasets.MotChallenge2DBox(ds_cfg)],
                                    [trackeval.metrics.HOTA({'PRINT_CONFIG': False})])
        per_seq = res['MotChallenge2DBox']['tracker']
        out = {}
        for s, r in per_seq.items():
            h = r['pedestrian']['HOTA']
            name = 'OVERALL' if s == 'COMBINED_SEQ' else s
            out[name] = {
                'HOTA': float(np.mean(h['HOTA'])), 'DetA': float(np.mean(h['DetA'])),
                'AssA': float(np.mean(h['AssA'])), 'LocA': float(np.mean(h['LocA'])),
                'alphas': py(trackeval.metrics.HOTA().array_labels),
                'HOTA_TP': py(h['HOTA_TP']), 'HOTA_FN': py(h['HOTA_FN']), 'HOTA_FP': py(h['HOTA_FP']),
                'HOTA_per_alpha': py(h['HOTA']), 'DetA_per_alpha': py(h['DetA']),
                'AssA_per_alpha': py(h['AssA']), 'LocA_per_alpha': py(h['LocA']),
            }
        return out
    finally:
        shutil.rmtree(work, ignore_errors=True)


def sequences_as_mot_root(flat):
    root = tempfile.mkdtemp(prefix='parity-root-')
    atexit.register(shutil.rmtree, root, True)
    for f in os.listdir(flat):
        for suffix, target in (('.gt.txt', os.path.join('gt', 'gt.txt')), ('.seqinfo.ini', 'seqinfo.ini')):
            if f.endswith(suffix):
                dest = os.path.join(root, f[:-len(suffix)], target)
                os.makedirs(os.path.dirname(dest), exist_ok=True)
                shutil.copy(os.path.join(flat, f), dest)
    return root


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    where = ap.add_mutually_exclusive_group(required=True)
    where.add_argument('--mot-root')
    where.add_argument('--sequences')
    ap.add_argument('--results', required=True)
    ap.add_argument('--out', required=True)
    a = ap.parse_args()
    if a.sequences:
        a.mot_root = sequences_as_mot_root(a.sequences)
    seqs = sorted(f[:-4] for f in os.listdir(a.results)
                  if f.endswith('.txt') and os.path.isfile(os.path.join(a.mot_root, f[:-4], 'gt', 'gt.txt')))
    if not seqs:
        sys.exit('no result file with a matching gt in ' + a.results)
    mmres = run_motmetrics(a.mot_root, a.results, seqs, 'scipy')
    others = {s: run_motmetrics(a.mot_root, a.results, seqs, s)
              for s in mm.lap.available_solvers if s != 'scipy'}
    teres = run_trackeval(a.mot_root, a.results, seqs)
    doc = {
        'tools': {'motmetrics': mm.__version__, 'motmetrics_solver': 'scipy',
                  'motmetrics_other_solvers': sorted(others),
                  'trackeval': getattr(trackeval, '__version__', 'unknown'), 'numpy': np.__version__},
        'sequences': seqs,
        'results': {},
    }
    for name in seqs + ['OVERALL']:
        r = {'motmetrics': mmres[name], 'trackeval_hota': teres[name]}
        for s, res in others.items():
            r['motmetrics_' + s] = res[name]
            diff = sorted(k for k in res[name] if json.dumps(res[name][k]) != json.dumps(mmres[name][k]))
            if diff:
                print('%s: py-motmetrics with %s differs from scipy in %s' % (name, s, ', '.join(diff)))
        doc['results'][name] = r
    with open(a.out, 'w') as f:
        json.dump(doc, f, indent=1, sort_keys=True)
        f.write('\n')


if __name__ == '__main__':
    main()

package org.visitortracker.metrics;

import org.visitortracker.core.assign.HungarianAssignment;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.mot.MotRow;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * MOTChallenge scorer for one sequence: CLEAR MOT, identity and HOTA figures from ground-truth and result rows.
 *
 * <p><b>Protocol</b> (MOT15, as py-motmetrics' {@code eval_motchallenge} app and TrackEval's MOT15 benchmark run
 * it): boxes are compared by intersection over union; a gt box and a result box may be matched for CLEAR MOT and
 * identity when IoU ≥ 0.5; gt rows with confidence below 1 (MOT15: conf 0) are dropped before anything else
 * (py-motmetrics {@code loadtxt(..., min_confidence=1)}; TrackEval drops conf 0 rows, the same on MOT15 files);
 * no class filtering and no distractor preprocessing (MOT15 gt has no classes). Every frame that appears in the gt
 * or in the results is evaluated: result boxes in frames without gt are false positives.
 *
 * <p><b>Sources.</b> CLEAR MOT: K. Bernardin, R. Stiefelhagen, "Evaluating Multiple Object Tracking Performance:
 * The CLEAR MOT Metrics", EURASIP JIVP 2008; reproduced rule for rule from py-motmetrics 1.4.0
 * ({@code motmetrics/mot.py MOTAccumulator.update}, {@code metrics.py}, {@code distances.iou_matrix}):
 * <ol>
 *   <li>distance = 1 − IoU computed on boxes shifted by (−1, −1) as {@code io.load_motchallenge} does (this only
 *       changes rounding, kept for bit-parity); pairs with distance &gt; 0.5 are forbidden;</li>
 *   <li>per frame, a gt object keeps the result id it was last matched to if that id is present and the pair
 *       is allowed (objects in file order, first free box with that id);</li>
 *   <li>the remaining pairs are matched by an optimal assignment with the largest number of allowed pairs and,
 *       among those, the least total distance ({@link HungarianAssignment});</li>
 *   <li>a match is an identity switch when the object was matched before to another result id (at any earlier
 *       frame: py-motmetrics' {@code max_switch_time} is infinite); unmatched gt are misses (FN), unmatched
 *       results false positives (FP);</li>
 *   <li>MOTA = 1 − (FN + IDSW + FP) / gt boxes; Frag = per gt object, number of times it goes from tracked to
 *       missed between its first and last tracked frame; MT/PT/ML = gt objects tracked in ≥ 80 %, in
 *       [20 %, 80 %), in &lt; 20 % of their frames.</li>
 * </ol>
 * Identity: E. Ristani, F. Solera, R. Zou, R. Cucchiara, C. Tomasi, "Performance Measures and a Data Set for
 * Multi-Target, Multi-Camera Tracking", ECCV workshops 2016; as py-motmetrics {@code id_global_assignment}: each
 * gt id is paired with at most one result id so that IDTP, the number of frames in which paired boxes have
 * IoU ≥ 0.5, is largest (we solve that maximum-weight matching directly; py-motmetrics' augmented
 * (gt+res)² matrix has the same optimum); IDFN = gt boxes − IDTP, IDFP = result boxes − IDTP.
 * HOTA: J. Luiten et al., "HOTA: A Higher Order Metric for Evaluating Multi-Object Tracking", IJCV 2021; as
 * TrackEval's {@code metrics/hota.py}: similarity = TrackEval's box IoU; a global alignment score per (gt id,
 * result id) from the summed per-frame Jaccard-normalised similarities; per frame an optimal assignment
 * maximising alignment × similarity (SciPy's algorithm, same tie-breaking); for each alpha the matched pairs
 * with similarity ≥ alpha count as TP; DetA, AssA, LocA, HOTA per alpha, reported as means over the 19 alphas.
 *
 * <p><b>Where we depart.</b> MOTP is reported as the mean IoU of the CLEAR matches (TrackEval's and the MOTChallenge
 * site's convention); py-motmetrics prints the mean distance 1 − IoU ({@link MotMetrics#motpDistance()}).
 * The same id twice in one frame is refused ({@link DuplicateIdException}), as TrackEval refuses it;
 * py-motmetrics would count both boxes. Result frames beyond the sequence length are scored as false positives
 * (py-motmetrics' behaviour); TrackEval refuses such files. Exact ties in the per-frame assignment (identical
 * boxes under different ids) are broken as SciPy breaks them: py-motmetrics does so with SciPy, its required
 * solver, but prefers the optional {@code lap} package when installed, which can break a tie the other way
 * (one switch more or less; see the TieBreak parity fixture). On real tracker output the solvers agree.
 * py-motmetrics' overall MOTP is NaN when one sequence has no match; ours is the mean over the matches.
 */
public final class MotEvaluator {
    /** CLEAR MOT / identity match threshold on IoU (py-motmetrics distth 0.5 on 1 − IoU). */
    public static final double IOU_THRESHOLD = 0.5;
    /** gt rows with conf below this are ignored, as py-motmetrics' {@code min_confidence=1}. */
    public static final double GT_MIN_CONFIDENCE = 1.0;
    private static final double EPS = Math.ulp(1.0); // np.finfo('float').eps

    public MotMetrics evaluate(List<MotRow> gtRows, List<MotRow> resultRows) {
        checkUniqueIds(gtRows, true);
        checkUniqueIds(resultRows, false);

        // py-motmetrics walks the frame levels of the unfiltered gt index, so frames holding only ignored gt rows
        // still count in num_frames.
        TreeSet<Integer> frames = new TreeSet<>();
        TreeMap<Integer, List<MotRow>> gt = new TreeMap<>();
        TreeMap<Integer, List<MotRow>> res = new TreeMap<>();
        for (MotRow r : gtRows) {
            frames.add(r.frame());
            if (r.conf() >= GT_MIN_CONFIDENCE) gt.computeIfAbsent(r.frame(), k -> new ArrayList<>()).add(r);
        }
        for (MotRow r : resultRows) {
            frames.add(r.frame());
            res.computeIfAbsent(r.frame(), k -> new ArrayList<>()).add(r);
        }

        Map<Integer, Integer> gtIndex = new HashMap<>();
        Map<Integer, Integer> resIndex = new HashMap<>();
        for (List<MotRow> l : gt.values()) for (MotRow r : l) gtIndex.putIfAbsent(r.id(), gtIndex.size());
        for (List<MotRow> l : res.values()) for (MotRow r : l) resIndex.putIfAbsent(r.id(), resIndex.size());

        Clear clear = new Clear(gtIndex.size(), resIndex.size());
        Hota hota = new Hota(gtIndex.size(), resIndex.size());
        for (int f : frames) {
            List<MotRow> g = gt.getOrDefault(f, List.of());
            List<MotRow> h = res.getOrDefault(f, List.of());
            int[] gi = new int[g.size()];
            int[] hi = new int[h.size()];
            for (int i = 0; i < gi.length; i++) gi[i] = gtIndex.get(g.get(i).id());
            for (int j = 0; j < hi.length; j++) hi[j] = resIndex.get(h.get(j).id());
            clear.frame(g, h, gi, hi);
            hota.addFrame(g, h, gi, hi);
        }
        long numObjects = gt.values().stream().mapToLong(List::size).sum();
        long numPredictions = resultRows.size();
        long idtp = clear.identityTruePositives();
        Hota.Result hr = hota.finish();
        return MotMetrics.fromCounts(frames.size(), numObjects, numPredictions, clear.uniqueObjects(),
                clear.tp, clear.fp, clear.fn, clear.idsw, clear.fragmentations(), clear.mostlyTracked(),
                clear.partiallyTracked(), clear.mostlyLost(), clear.sumDistance,
                idtp, numPredictions - idtp, numObjects - idtp, hr.tp, hr.fn, hr.fp, hr.assA, hr.locA);
    }

    private static void checkUniqueIds(List<MotRow> rows, boolean groundTruth) {
        Map<Long, Integer> seen = new HashMap<>();
        for (int k = 0; k < rows.size(); k++) {
            MotRow r = rows.get(k);
            Integer first = seen.putIfAbsent(((long) r.frame() << 32) ^ (r.id() & 0xffffffffL), k);
            if (first != null) throw new DuplicateIdException(groundTruth, r.frame(), r.id(), first, k);
        }
    }

    /** 1 − IoU exactly as py-motmetrics computes it (boxes shifted by −1 on load), NaN when above 0.5. */
    static double motmetricsDistance(BoundingBox a, BoundingBox b) {
        double ax0 = a.x() - 1, ay0 = a.y() - 1, ax1 = ax0 + a.width(), ay1 = ay0 + a.height();
        double bx0 = b.x() - 1, by0 = b.y() - 1, bx1 = bx0 + b.width(), by1 = by0 + b.height();
        double iw = Math.max(Math.min(ax1, bx1) - Math.max(ax0, bx0), 0);
        double ih = Math.max(Math.min(ay1, by1) - Math.max(ay0, by0), 0);
        double inter = iw * ih;
        double aVol = Math.max(ax1 - ax0, 0) * Math.max(ay1 - ay0, 0);
        double bVol = Math.max(bx1 - bx0, 0) * Math.max(by1 - by0, 0);
        double iou = inter == 0 ? 0 : inter / (aVol + bVol - inter);
        double d = 1 - iou;
        return d > 1 - IOU_THRESHOLD ? Double.NaN : d;
    }

    /** IoU exactly as TrackEval's {@code _calculate_box_ious(..., box_format='xywh')}. */
    static double trackEvalIou(BoundingBox a, BoundingBox b) {
        double ax1 = a.x() + a.width(), ay1 = a.y() + a.height();
        double bx1 = b.x() + b.width(), by1 = b.y() + b.height();
        double inter = Math.max(Math.min(ax1, bx1) - Math.max(a.x(), b.x()), 0)
                * Math.max(Math.min(ay1, by1) - Math.max(a.y(), b.y()), 0);
        double area1 = (ax1 - a.x()) * (ay1 - a.y());
        double area2 = (bx1 - b.x()) * (by1 - b.y());
        double union = area1 + area2 - inter;
        if (area1 <= EPS || area2 <= EPS || union <= EPS) inter = 0;
        if (union <= EPS) union = 1;
        return inter / union;
    }

    /** py-motmetrics' MOTAccumulator plus the per-object bookkeeping its metrics derive from the event log. */
    private static final class Clear {
        final Map<Integer, Integer> lastMatch = new HashMap<>(); // gt index -> result index (py-motmetrics' m)
        final List<List<Boolean>> trackedHistory = new ArrayList<>(); // per gt index: true = matched, false = miss
        final long[][] pairFrames; // frames in which a gt/result pair is within the threshold (identity TPs)
        long tp, fp, fn, idsw;
        double sumDistance;

        Clear(int nGt, int nRes) {
            pairFrames = new long[nGt][nRes];
            for (int i = 0; i < nGt; i++) trackedHistory.add(new ArrayList<>());
        }

        void frame(List<MotRow> g, List<MotRow> h, int[] gi, int[] hi) {
            int no = g.size(), nh = h.size();
            double[][] d = new double[no][nh];
            for (int i = 0; i < no; i++) {
                for (int j = 0; j < nh; j++) {
                    d[i][j] = motmetricsDistance(g.get(i).box(), h.get(j).box());
                    if (!Double.isNaN(d[i][j])) pairFrames[gi[i]][hi[j]]++;
                }
            }
            boolean[] oMasked = new boolean[no];
            boolean[] hMasked = new boolean[nh];
            if (no > 0 && nh > 0) {
                // 1. carry forward last frame's correspondences still within the threshold
                for (int i = 0; i < no; i++) {
                    Integer prev = lastMatch.get(gi[i]);
                    if (prev == null) continue;
                    int j = -1;
                    for (int k = 0; k < nh; k++) {
                        if (!hMasked[k] && hi[k] == prev) { j = k; break; }
                    }
                    if (j < 0 || Double.isNaN(d[i][j])) continue;
                    oMasked[i] = hMasked[j] = true;
                    tp++;
                    sumDistance += d[i][j];
                }
                // 2. optimal assignment of the rest
                double[][] rest = new double[no][nh];
                for (int i = 0; i < no; i++) {
                    for (int j = 0; j < nh; j++) rest[i][j] = (oMasked[i] || hMasked[j]) ? Double.NaN : d[i][j];
                }
                int[] a = HungarianAssignment.solve(rest);
                for (int i = 0; i < no; i++) {
                    int j = a[i];
                    if (j < 0) continue;
                    Integer prev = lastMatch.get(gi[i]);
                    if (prev != null && prev != hi[j]) idsw++;
                    tp++;
                    sumDistance += d[i][j];
                    oMasked[i] = hMasked[j] = true;
                    lastMatch.put(gi[i], hi[j]);
                }
            }
            for (int i = 0; i < no; i++) {
                if (!oMasked[i]) fn++;
                trackedHistory.get(gi[i]).add(oMasked[i]);
            }
            for (int j = 0; j < nh; j++) if (!hMasked[j]) fp++;
        }

        long uniqueObjects() {
            return trackedHistory.stream().filter(l -> !l.isEmpty()).count();
        }

        private double ratio(List<Boolean> l) {
            long n = l.stream().filter(b -> b).count();
            return (double) n / l.size();
        }

        long mostlyTracked() {
            return trackedHistory.stream().filter(l -> !l.isEmpty() && ratio(l) >= 0.8).count();
        }

        long partiallyTracked() {
            return trackedHistory.stream().filter(l -> !l.isEmpty() && ratio(l) >= 0.2 && ratio(l) < 0.8).count();
        }

        long mostlyLost() {
            return trackedHistory.stream().filter(l -> !l.isEmpty() && ratio(l) < 0.2).count();
        }

        long fragmentations() {
            long frag = 0;
            for (List<Boolean> l : trackedHistory) {
                int first = l.indexOf(true), last = l.lastIndexOf(true);
                if (first < 0) continue;
                for (int k = first + 1; k <= last; k++) if (l.get(k - 1) && !l.get(k)) frag++;
            }
            return frag;
        }

        long identityTruePositives() {
            int nGt = pairFrames.length;
            if (nGt == 0 || pairFrames[0].length == 0) return 0;
            double[][] cost = new double[nGt][pairFrames[0].length];
            for (int i = 0; i < nGt; i++) for (int j = 0; j < cost[i].length; j++) cost[i][j] = -pairFrames[i][j];
            int[] a = HungarianAssignment.solve(cost);
            long idtp = 0;
            for (int i = 0; i < nGt; i++) if (a[i] >= 0) idtp += pairFrames[i][a[i]];
            return idtp;
        }
    }

    /** TrackEval's HOTA.eval_sequence. */
    private static final class Hota {
        final int nGt, nRes;
        final List<double[][]> sims = new ArrayList<>();
        final List<int[]> gtIds = new ArrayList<>();
        final List<int[]> resIds = new ArrayList<>();
        final double[][] potential;
        final double[] gtCount;
        final double[] resCount;
        long gtDets, resDets;

        record Result(long[] tp, long[] fn, long[] fp, double[] assA, double[] locA) {}

        Hota(int nGt, int nRes) {
            this.nGt = nGt;
            this.nRes = nRes;
            potential = new double[nGt][nRes];
            gtCount = new double[nGt];
            resCount = new double[nRes];
        }

        void addFrame(List<MotRow> g, List<MotRow> h, int[] gi, int[] hi) {
            int ng = g.size(), nh = h.size();
            double[][] s = new double[ng][nh];
            double[] rowSum = new double[ng], colSum = new double[nh];
            for (int i = 0; i < ng; i++) {
                for (int j = 0; j < nh; j++) {
                    s[i][j] = trackEvalIou(g.get(i).box(), h.get(j).box());
                    rowSum[i] += s[i][j];
                    colSum[j] += s[i][j];
                }
            }
            for (int i = 0; i < ng; i++) {
                for (int j = 0; j < nh; j++) {
                    double denom = colSum[j] + rowSum[i] - s[i][j];
                    if (denom > EPS) potential[gi[i]][hi[j]] += s[i][j] / denom;
                }
            }
            for (int id : gi) gtCount[id]++;
            for (int id : hi) resCount[id]++;
            gtDets += ng;
            resDets += nh;
            sims.add(s);
            gtIds.add(gi);
            resIds.add(hi);
        }

        Result finish() {
            int na = MotMetrics.ALPHAS.length;
            long[] tp = new long[na], fn = new long[na], fp = new long[na];
            double[] assA = new double[na], locA = new double[na];
            if (resDets == 0 || gtDets == 0) {
                // TrackEval's early return for an empty side
                for (int a = 0; a < na; a++) {
                    fn[a] = resDets == 0 ? gtDets : 0;
                    fp[a] = resDets == 0 ? 0 : resDets;
                    locA[a] = 1.0;
                }
                return new Result(tp, fn, fp, assA, locA);
            }
            double[][] align = new double[nGt][nRes];
            for (int i = 0; i < nGt; i++) {
                for (int j = 0; j < nRes; j++) {
                    align[i][j] = potential[i][j] / (gtCount[i] + resCount[j] - potential[i][j]);
                }
            }
            // matched frames per (gt id, result id) and alpha; sparse, most pairs never match
            Map<Long, long[]> matches = new HashMap<>();
            for (int t = 0; t < sims.size(); t++) {
                int[] gi = gtIds.get(t), hi = resIds.get(t);
                double[][] s = sims.get(t);
                if (gi.length == 0) {
                    for (int a = 0; a < na; a++) fp[a] += hi.length;
                    continue;
                }
                if (hi.length == 0) {
                    for (int a = 0; a < na; a++) fn[a] += gi.length;
                    continue;
                }
                double[][] negScore = new double[gi.length][hi.length];
                for (int i = 0; i < gi.length; i++) {
                    for (int j = 0; j < hi.length; j++) negScore[i][j] = -(align[gi[i]][hi[j]] * s[i][j]);
                }
                int[] assign = HungarianAssignment.solve(negScore);
                for (int a = 0; a < na; a++) {
                    double alpha = MotMetrics.ALPHAS[a];
                    int n = 0;
                    double loc = 0;
                    for (int i = 0; i < gi.length; i++) {
                        int j = assign[i];
                        if (j < 0 || !(s[i][j] >= alpha - EPS)) continue;
                        n++;
                        loc += s[i][j];
                        matches.computeIfAbsent(((long) gi[i] << 32) | hi[j], k -> new long[na])[a]++;
                    }
                    tp[a] += n;
                    fn[a] += gi.length - n;
                    fp[a] += hi.length - n;
                    locA[a] += loc;
                }
            }
            for (int a = 0; a < na; a++) {
                double sum = 0;
                for (Map.Entry<Long, long[]> e : matches.entrySet()) {
                    double m = e.getValue()[a];
                    if (m == 0) continue;
                    int i = (int) (e.getKey() >>> 32), j = (int) (long) e.getKey();
                    sum += m * (m / Math.max(1, gtCount[i] + resCount[j] - m));
                }
                assA[a] = sum / Math.max(1, tp[a]);
                locA[a] = Math.max(1e-10, locA[a]) / Math.max(1e-10, tp[a]);
            }
            return new Result(tp, fn, fp, assA, locA);
        }
    }
}

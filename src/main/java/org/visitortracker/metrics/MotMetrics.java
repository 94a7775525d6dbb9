package org.visitortracker.metrics;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Scores of one sequence (or of several combined), with the raw counts needed to combine them.
 *
 * <p>Counts follow py-motmetrics 1.4.0's names: {@code numObjects} = gt boxes evaluated, {@code numPredictions}
 * = result boxes, {@code tp} = {@code num_detections} (matches + switches), {@code fn} = misses, {@code fp} =
 * false positives, {@code idsw} = switches, {@code frag} = fragmentations, {@code mt/pt/ml} = mostly
 * tracked / partially tracked / mostly lost gt tracks, {@code idtp/idfp/idfn} = identity counts,
 * {@code sumMatchDistance} = Σ(1 − IoU) over matches (py-motmetrics' distance column).
 *
 * <p>MOTP here is the mean IoU of the matched pairs, the way TrackEval and the MOTChallenge site report
 * it, i.e. {@code 1 − motp} of py-motmetrics (which reports the mean distance 1 − IoU);
 * {@link #motpDistance()} gives py-motmetrics' figure.
 *
 * <p>HOTA per alpha ({@link #ALPHAS}, 0.05..0.95 step 0.05, the same doubles as TrackEval's
 * {@code np.arange(0.05, 0.99, 0.05)}): {@code hotaTp/hotaFn/hotaFp} counts, {@code assA} and {@code locA}
 * per alpha; {@code hota, detA, assAMean, locAMean} are the means over alphas, as TrackEval summarises.
 *
 * <p>Ratios with a zero denominator are NaN or infinite (as numpy's quiet divide gives them) and are written
 * as JSON null by {@link #toJsonMap()}.
 */
public record MotMetrics(
        long numFrames, long numObjects, long numPredictions, long numUniqueObjects,
        long tp, long fp, long fn, long idsw, long frag, long mt, long pt, long ml,
        double sumMatchDistance,
        long idtp, long idfp, long idfn,
        long[] hotaTp, long[] hotaFn, long[] hotaFp, double[] assA, double[] locA,
        double mota, double motp, double recall, double precision,
        double idf1, double idp, double idr,
        double hota, double detA, double assAMean, double locAMean) {

    /** HOTA's localisation thresholds, bit-identical to TrackEval's {@code np.arange(0.05, 0.99, 0.05)}. */
    public static final double[] ALPHAS = alphas();

    /** The keys of {@link #toJsonMap()}, in order. */
    public static final List<String> JSON_KEYS = List.of("MOTA", "MOTP", "IDF1", "IDP", "IDR", "HOTA", "DetA",
            "AssA", "LocA", "IDSW", "FP", "FN", "TP", "MT", "PT", "ML", "Frag", "Recall", "Precision");

    private static double[] alphas() {
        double[] a = new double[19];
        for (int i = 0; i < a.length; i++) a[i] = 0.05 + i * 0.05; // numpy arange: start + i * step
        return a;
    }

    public MotMetrics {
        int n = ALPHAS.length;
        if (hotaTp.length != n || hotaFn.length != n || hotaFp.length != n || assA.length != n || locA.length != n) {
            throw new IllegalArgumentException("HOTA arrays must have one entry per alpha (" + n + ")");
        }
        hotaTp = hotaTp.clone();
        hotaFn = hotaFn.clone();
        hotaFp = hotaFp.clone();
        assA = assA.clone();
        locA = locA.clone();
    }

    /** Builds the record from raw counts, computing every ratio the way py-motmetrics and TrackEval do. */
    public static MotMetrics fromCounts(long numFrames, long numObjects, long numPredictions, long numUniqueObjects,
                                        long tp, long fp, long fn, long idsw, long frag, long mt, long pt, long ml,
                                        double sumMatchDistance, long idtp, long idfp, long idfn,
                                        long[] hotaTp, long[] hotaFn, long[] hotaFp, double[] assA, double[] locA) {
        double mota = 1.0 - (double) (fn + idsw + fp) / numObjects;
        double motp = 1.0 - sumMatchDistance / tp;
        double recall = (double) tp / numObjects;
        double precision = (double) tp / (fp + tp);
        double idp = (double) idtp / (idtp + idfp);
        double idr = (double) idtp / (idtp + idfn);
        double idf1 = 2.0 * idtp / (numObjects + numPredictions);
        double hotaSum = 0, detSum = 0, assSum = 0, locSum = 0;
        for (int a = 0; a < ALPHAS.length; a++) {
            double det = detA(hotaTp[a], hotaFn[a], hotaFp[a]);
            hotaSum += Math.sqrt(det * assA[a]);
            detSum += det;
            assSum += assA[a];
            locSum += locA[a];
        }
        int n = ALPHAS.length;
        return new MotMetrics(numFrames, numObjects, numPredictions, numUniqueObjects, tp, fp, fn, idsw, frag,
                mt, pt, ml, sumMatchDistance, idtp, idfp, idfn, hotaTp, hotaFn, hotaFp, assA, locA,
                mota, motp, recall, precision, idf1, idp, idr, hotaSum / n, detSum / n, assSum / n, locSum / n);
    }

    private static double detA(long tp, long fn, long fp) {
        return tp / Math.max(1.0, tp + fn + fp);
    }

    /** py-motmetrics' MOTP: mean distance 1 − IoU of the matches (= 1 − {@link #motp()}). */
    public double motpDistance() {
        return sumMatchDistance / tp;
    }

    public double[] detAPerAlpha() {
        double[] d = new double[ALPHAS.length];
        for (int a = 0; a < d.length; a++) d[a] = detA(hotaTp[a], hotaFn[a], hotaFp[a]);
        return d;
    }

    public double[] hotaPerAlpha() {
        double[] d = detAPerAlpha();
        for (int a = 0; a < d.length; a++) d[a] = Math.sqrt(d[a] * assA[a]);
        return d;
    }

    @Override public long[] hotaTp() { return hotaTp.clone(); }
    @Override public long[] hotaFn() { return hotaFn.clone(); }
    @Override public long[] hotaFp() { return hotaFp.clone(); }
    @Override public double[] assA() { return assA.clone(); }
    @Override public double[] locA() { return locA.clone(); }

    /**
     * The overall row of several sequences. CLEAR MOT and identity as py-motmetrics' {@code compute_overall}:
     * counts summed, ratios recomputed from the sums (MOTP from the summed distances, which equals
     * py-motmetrics' detection-weighted mean except that a sequence without any match does not make it NaN).
     * HOTA as TrackEval's {@code HOTA.combine_sequences}: TP/FN/FP summed per alpha, AssA and LocA averaged
     * weighted by each sequence's TP.
     */
    public static MotMetrics combine(List<MotMetrics> parts) {
        int n = ALPHAS.length;
        long frames = 0, objects = 0, preds = 0, unique = 0, tp = 0, fp = 0, fn = 0, sw = 0, frag = 0;
        long mt = 0, pt = 0, ml = 0, idtp = 0, idfp = 0, idfn = 0;
        double dist = 0;
        long[] htp = new long[n], hfn = new long[n], hfp = new long[n];
        double[] assW = new double[n], locW = new double[n];
        for (MotMetrics m : parts) {
            frames += m.numFrames; objects += m.numObjects; preds += m.numPredictions; unique += m.numUniqueObjects;
            tp += m.tp; fp += m.fp; fn += m.fn; sw += m.idsw; frag += m.frag;
            mt += m.mt; pt += m.pt; ml += m.ml; idtp += m.idtp; idfp += m.idfp; idfn += m.idfn;
            dist += m.sumMatchDistance;
            for (int a = 0; a < n; a++) {
                htp[a] += m.hotaTp[a];
                hfn[a] += m.hotaFn[a];
                hfp[a] += m.hotaFp[a];
                assW[a] += m.assA[a] * m.hotaTp[a];
                locW[a] += m.locA[a] * m.hotaTp[a];
            }
        }
        double[] ass = new double[n], loc = new double[n];
        for (int a = 0; a < n; a++) {
            ass[a] = assW[a] / Math.max(1.0, htp[a]);
            loc[a] = Math.max(1e-10, locW[a]) / Math.max(1e-10, htp[a]);
        }
        return fromCounts(frames, objects, preds, unique, tp, fp, fn, sw, frag, mt, pt, ml, dist, idtp, idfp, idfn,
                htp, hfn, hfp, ass, loc);
    }

    /**
     * The figures under the keys of {@link #JSON_KEYS}: ratios as fractions (Double, null when undefined),
     * counts as Long.
     */
    public Map<String, Object> toJsonMap() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("MOTA", ratio(mota));
        m.put("MOTP", ratio(motp));
        m.put("IDF1", ratio(idf1));
        m.put("IDP", ratio(idp));
        m.put("IDR", ratio(idr));
        m.put("HOTA", ratio(hota));
        m.put("DetA", ratio(detA));
        m.put("AssA", ratio(assAMean));
        m.put("LocA", ratio(locAMean));
        m.put("IDSW", idsw);
        m.put("FP", fp);
        m.put("FN", fn);
        m.put("TP", tp);
        m.put("MT", mt);
        m.put("PT", pt);
        m.put("ML", ml);
        m.put("Frag", frag);
        m.put("Recall", ratio(recall));
        m.put("Precision", ratio(precision));
        return m;
    }

    private static Double ratio(double x) {
        return Double.isFinite(x) ? x : null;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof MotMetrics m)) return false;
        return toString().equals(m.toString());
    }

    @Override
    public int hashCode() {
        return toString().hashCode();
    }

    @Override
    public String toString() {
        return "MotMetrics[frames=" + numFrames + ", objects=" + numObjects + ", predictions=" + numPredictions
                + ", uniqueObjects=" + numUniqueObjects + ", tp=" + tp + ", fp=" + fp + ", fn=" + fn
                + ", idsw=" + idsw + ", frag=" + frag + ", mt=" + mt + ", pt=" + pt + ", ml=" + ml
                + ", sumMatchDistance=" + sumMatchDistance + ", idtp=" + idtp + ", idfp=" + idfp + ", idfn=" + idfn
                + ", hotaTp=" + Arrays.toString(hotaTp) + ", hotaFn=" + Arrays.toString(hotaFn)
                + ", hotaFp=" + Arrays.toString(hotaFp) + ", assA=" + Arrays.toString(assA)
                + ", locA=" + Arrays.toString(locA) + ", MOTA=" + mota + ", MOTP=" + motp + ", IDF1=" + idf1
                + ", HOTA=" + hota + "]";
    }
}

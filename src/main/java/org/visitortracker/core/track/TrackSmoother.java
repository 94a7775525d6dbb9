package org.visitortracker.core.track;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Offline refinement: smooths each visitor's boxes over time, after {@link GapInterpolator} has filled
 * the short gaps. The idea is StrongSORT's Gaussian-smoothed interpolation (GSI, Du et al. 2023): the
 * online filter's box lags a walking person, since it only knows the past, and a smoother that sees
 * both sides does not.
 *
 * <p>Departure from GSI: GSI fits a Gaussian process (RBF kernel) to each coordinate; we use local-linear
 * kernel regression with a Gaussian kernel (Fan and Gijbels 1996, "Local Polynomial Modelling"). It has
 * the same kernel, leaves a straight walk unchanged (a locally constant smoother, Nadaraya-Watson, pulls
 * both ends of a run inwards: measured, it gains less), and has no numerical conditioning to guard. The
 * centre, width and height are smoothed, each run of consecutive frames on its own: across a gap longer
 * than the interpolation filled, the person may have turned. The kernel is cut at 4 sigma (weights below
 * 3e-4 of the centre's).
 */
public final class TrackSmoother {
    private TrackSmoother() {}

    /**
     * The whole offline refinement: {@code rows} with every visitor's gaps of at most {@code maxGapFrames}
     * filled ({@link GapInterpolator}), then smoothed; sorted by frame, then id.
     */
    public static List<TrackedObject> fillAndSmooth(List<TrackedObject> rows, int maxGapFrames, double sigmaFrames) {
        List<TrackedObject> filled = new ArrayList<>(rows);
        filled.addAll(GapInterpolator.fill(rows, maxGapFrames));
        return smooth(filled, sigmaFrames);
    }

    /**
     * Every row of {@code rows}, with its box replaced by the smoothed one; sorted by frame, then id.
     *
     * @param sigmaFrames the kernel's standard deviation in frames; 0 returns the rows unchanged (sorted)
     */
    public static List<TrackedObject> smooth(List<TrackedObject> rows, double sigmaFrames) {
        if (!(sigmaFrames >= 0)) throw new IllegalArgumentException("sigma must be >= 0, got " + sigmaFrames);
        Map<Integer, List<TrackedObject>> byId = new TreeMap<>();
        for (TrackedObject t : rows) byId.computeIfAbsent(t.visitorId(), k -> new ArrayList<>()).add(t);
        List<TrackedObject> out = new ArrayList<>(rows.size());
        for (List<TrackedObject> track : byId.values()) {
            track.sort(Comparator.comparingInt(TrackedObject::frame));
            int start = 0;
            for (int i = 1; i <= track.size(); i++) {
                if (i == track.size() || track.get(i).frame() != track.get(i - 1).frame() + 1) {
                    smoothRun(track.subList(start, i), sigmaFrames, out);
                    start = i;
                }
            }
        }
        out.sort(Comparator.comparingInt(TrackedObject::frame).thenComparingInt(TrackedObject::visitorId));
        return out;
    }

    private static void smoothRun(List<TrackedObject> run, double sigma, List<TrackedObject> out) {
        int n = run.size();
        if (sigma == 0 || n < 3) {
            out.addAll(run);
            return;
        }
        double[][] v = new double[n][];
        for (int i = 0; i < n; i++) {
            BoundingBox b = run.get(i).box();
            v[i] = new double[] {b.centerX(), b.centerY(), b.width(), b.height()};
        }
        int reach = (int) Math.ceil(4 * sigma);
        for (int i = 0; i < n; i++) {
            // Weighted least squares of a line through the run's values around frame i, evaluated at i.
            double s0 = 0, s1 = 0, s2 = 0;
            double[] t0 = new double[4], t1 = new double[4];
            for (int j = Math.max(0, i - reach); j <= Math.min(n - 1, i + reach); j++) {
                double d = j - i;
                double w = Math.exp(-0.5 * d * d / (sigma * sigma));
                s0 += w;
                s1 += w * d;
                s2 += w * d * d;
                for (int c = 0; c < 4; c++) {
                    t0[c] += w * v[j][c];
                    t1[c] += w * d * v[j][c];
                }
            }
            double det = s0 * s2 - s1 * s1;
            TrackedObject o = run.get(i);
            if (det <= 1e-12 * s0 * s0) {
                out.add(o);
                continue;
            }
            double[] e = new double[4];
            for (int c = 0; c < 4; c++) e[c] = (s2 * t0[c] - s1 * t1[c]) / det;
            double w = Math.max(e[2], 1e-6), h = Math.max(e[3], 1e-6);
            out.add(new TrackedObject(o.frame(), o.visitorId(), new BoundingBox(e[0] - w / 2, e[1] - h / 2, w, h), o.confidence()));
        }
    }
}

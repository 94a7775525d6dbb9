package org.visitortracker.core.analysis;

import org.visitortracker.core.model.Prediction;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.Iterator;
import java.util.Map;

/**
 * Predicts each visitor's image foot point {@code horizon} frames ahead from its history (the
 * paper's behaviour-prediction agent). The model is a damped constant-velocity extrapolation of the
 * least-squares velocity over the last {@code window} points: visitors of a site stop and turn often,
 * so the full velocity over a long horizon overshoots; {@code damping} in (0,1] shrinks it per frame
 * (v * (1 - damping^h) / (1 - damping) total displacement). Every prediction is kept until its target
 * frame arrives, then scored, so the mean error in pixels is measured, not assumed.
 */
public final class BehaviourPredictor {
    private final int window;
    private final int horizon;
    private final double damping;
    private final Map<Integer, Deque<double[]>> history = new HashMap<>();
    private final Map<Integer, Deque<Prediction>> pending = new HashMap<>();
    private double errorSum;
    private long errorCount;

    public BehaviourPredictor(int window, int horizon, double damping) {
        if (window < 2 || horizon < 1 || !(damping > 0 && damping <= 1)) {
            throw new IllegalArgumentException("window >= 2, horizon >= 1, 0 < damping <= 1");
        }
        this.window = window;
        this.horizon = horizon;
        this.damping = damping;
    }

    /** Adds an observed foot point; returns the prediction made from it (null with too little history). */
    public Prediction observe(int visitorId, int frame, double x, double y) {
        score(visitorId, frame, x, y);
        Deque<double[]> h = history.computeIfAbsent(visitorId, k -> new ArrayDeque<>());
        if (!h.isEmpty() && h.peekLast()[0] >= frame) return null;
        h.addLast(new double[] {frame, x, y});
        while (h.size() > window) h.removeFirst();
        if (h.size() < 2) return null;
        double[] v = velocity(h);
        double gain = damping == 1 ? horizon : (1 - Math.pow(damping, horizon)) / (1 - damping);
        Prediction p = new Prediction(visitorId, frame, horizon, x + v[0] * gain, y + v[1] * gain);
        pending.computeIfAbsent(visitorId, k -> new ArrayDeque<>()).addLast(p);
        return p;
    }

    private void score(int visitorId, int frame, double x, double y) {
        Deque<Prediction> q = pending.get(visitorId);
        if (q == null) return;
        for (Iterator<Prediction> it = q.iterator(); it.hasNext(); ) {
            Prediction p = it.next();
            int target = p.frame() + p.horizon();
            if (target == frame) {
                errorSum += Math.hypot(p.x() - x, p.y() - y);
                errorCount++;
                it.remove();
            } else if (target < frame) {
                it.remove(); // the visitor was not seen at the target frame: nothing to score against
            }
        }
    }

    private static double[] velocity(Deque<double[]> h) {
        double n = h.size(), st = 0, stt = 0, sx = 0, sy = 0, stx = 0, sty = 0;
        for (double[] p : h) {
            st += p[0]; stt += p[0] * p[0]; sx += p[1]; sy += p[2]; stx += p[0] * p[1]; sty += p[0] * p[2];
        }
        double den = n * stt - st * st;
        if (den == 0) return new double[] {0, 0};
        return new double[] {(n * stx - st * sx) / den, (n * sty - st * sy) / den};
    }

    public void forget(int visitorId) {
        history.remove(visitorId);
        pending.remove(visitorId);
    }

    /** Mean Euclidean error (pixels) of the predictions whose target frame has been observed; NaN if none. */
    public double meanError() {
        return errorCount == 0 ? Double.NaN : errorSum / errorCount;
    }

    public long scoredPredictions() {
        return errorCount;
    }

    public int horizon() {
        return horizon;
    }
}

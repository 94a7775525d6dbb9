package org.visitortracker.core.analysis;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.Map;

/**
 * The last few positions of every visitor, for velocity estimates. A least-squares line over a
 * short window is used instead of the last two points: detector jitter of a few pixels would
 * otherwise turn a standing visitor into a walking one (and raise false speed alarms).
 */
final class KinematicsWindow {
    private final int window;
    private final Map<Integer, Deque<GroundPoint>> history = new HashMap<>();

    KinematicsWindow(int window) {
        if (window < 2) throw new IllegalArgumentException("window must be >= 2");
        this.window = window;
    }

    void add(GroundPoint p) {
        Deque<GroundPoint> d = history.computeIfAbsent(p.visitorId(), k -> new ArrayDeque<>());
        if (!d.isEmpty() && d.peekLast().frame() >= p.frame()) return; // repeated or out-of-order frame
        d.addLast(p);
        while (d.size() > window) d.removeFirst();
    }

    void forget(int visitorId) {
        history.remove(visitorId);
    }

    /** Velocity (plane units per frame) by least squares over the window; null with fewer than 2 points. */
    double[] velocityPerFrame(int visitorId) {
        Deque<GroundPoint> d = history.get(visitorId);
        if (d == null || d.size() < 2) return null;
        double n = d.size(), st = 0, stt = 0, sx = 0, sy = 0, stx = 0, sty = 0;
        for (GroundPoint p : d) {
            double t = p.frame();
            st += t; stt += t * t;
            sx += p.planeX(); sy += p.planeY();
            stx += t * p.planeX(); sty += t * p.planeY();
        }
        double den = n * stt - st * st;
        if (den == 0) return null;
        return new double[] {(n * stx - st * sx) / den, (n * sty - st * sy) / den};
    }

    int tracked() {
        return history.size();
    }
}

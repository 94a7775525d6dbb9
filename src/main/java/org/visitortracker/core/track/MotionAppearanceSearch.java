package org.visitortracker.core.track;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.track.internal.GatedAssignment;

import java.util.ArrayList;
import java.util.List;

/**
 * Lost-visitor search of {@link VisitorTracker}: each lost visitor is expected at its last centre
 * moved on by its velocity for the frames it has been missing (constant velocity through the
 * occlusion). A detection is a candidate when its centre lies within a gate around that point whose
 * radius, in units of the visitor's last box height, starts at {@code search-gate} and widens by
 * {@code search-gate-growth} per second missing (the longer the gap, the less the straight line
 * holds), and when its height is within {@code search-size-ratio} of the last one. Cost = distance /
 * radius + search-appearance-weight * (1 - histogram correlation) when both histograms exist; the
 * assignment is exact (Hungarian) over all lost visitors and candidates of the frame.
 * A detection outside the motion gate is still a candidate when both histograms exist and correlate
 * at least {@code search-reentry-similarity} (re-entry elsewhere); cost 1 + appearance term, so any
 * motion-consistent candidate wins. Visitors lost longer than {@code search-seconds} are not searched.
 */
public final class MotionAppearanceSearch extends LostVisitorStore {
    private final TrackerConfig cfg;
    private final double frameRate;
    private final int maxFrames;

    public MotionAppearanceSearch(TrackerConfig cfg, double frameRate) {
        if (!(frameRate > 0)) throw new IllegalArgumentException("frame rate must be > 0, got " + frameRate);
        this.cfg = cfg;
        this.frameRate = frameRate;
        this.maxFrames = TrackerConfig.frames(cfg.searchSeconds(), frameRate);
    }

    /** Where the visitor should be at {@code frame}: centre x, centre y. */
    public static double[] expectedCentre(LostVisitor v, int frame) {
        int dt = frame - v.lastFrame();
        BoundingBox b = v.lastBox();
        return new double[]{b.centerX() + v.vx() * dt, b.centerY() + v.vy() * dt};
    }

    /** Matching cost of visitor v and a detection at frame; NaN when outside the gate. */
    public double cost(LostVisitor v, int frame, BoundingBox box, ColorHistogram appearance) {
        int dt = frame - v.lastFrame();
        if (dt <= 0 || dt > maxFrames) return Double.NaN;
        double h = Math.max(v.lastBox().height(), 1);
        double ratio = Math.max(h, box.height()) / Math.max(Math.min(h, box.height()), 1e-6);
        if (ratio > cfg.searchSizeRatio()) return Double.NaN;
        double[] c = expectedCentre(v, frame);
        double radius = h * (cfg.searchGate() + cfg.searchGateGrowth() * dt / frameRate);
        double d = Math.hypot(box.centerX() - c[0], box.centerY() - c[1]);
        double sim = appearance != null && v.model() != null ? cfg.similarity(appearance, v.model()) : Double.NaN;
        double appearanceCost = Double.isNaN(sim) ? 0 : cfg.searchAppearanceWeight() * (1 - sim);
        // Inside the motion gate a candidate must still look like the visitor: the longer the gap, the more
        // people the widening gate holds, and motion alone cannot tell them apart.
        if (d <= radius) {
            if (Double.isNaN(sim)) return d / radius;
            if (sim < cfg.searchMinSimilarity() || !withinJointGate(d / radius, sim)) return Double.NaN;
            return d / radius + appearanceCost;
        }
        // Outside the motion gate (came back elsewhere, turned round while out of sight): only a
        // nearly identical histogram brings the visitor back, ranked after every motion-consistent
        // candidate. Not the paper's 0.8: on PETS09-S2L1 14 % of pairs of different people correlate
        // at least 0.8 (half of the same person's pairs do), and such re-entries cost IDF1.
        if (!Double.isNaN(sim) && sim >= cfg.searchReentrySimilarity()) return 1 + appearanceCost;
        return Double.NaN;
    }

    /**
     * The two gates, each normalised to 0 (perfect) .. 1 (at its limit), must not add up to more than
     * {@code search-joint-gate}. Two separate gates (Deep SORT's admissibility: each cue within its own
     * threshold) accept a candidate that is at the edge of both, far from where the visitor should be
     * and only just similar enough; evidence from two independent cues that are each barely plausible
     * is weak evidence together. On the demo video that corner held one wrong recovery (someone leaving
     * where someone else enters), the right ones lie well inside it (docs/tracker.md, "The joint gate (session 5)").
     * 2 is the square of the two gates alone; without histograms the rule does nothing.
     */
    private boolean withinJointGate(double motion, double sim) {
        double span = 1 - cfg.searchMinSimilarity();
        double dissimilarity = span > 0 ? (1 - sim) / span : 0;
        return motion + dissimilarity <= cfg.searchJointGate();
    }

    @Override
    public List<Recovery> search(int frame, List<AssociationStep.UnmatchedDetection> unmatched) {
        List<LostVisitor> rows = new ArrayList<>();
        for (LostVisitor v : lost.values()) if (v.lastFrame() < frame) rows.add(v);
        List<Recovery> out = new ArrayList<>();
        if (rows.isEmpty() || unmatched.isEmpty()) return out;
        double[][] cost = new double[rows.size()][unmatched.size()];
        for (int i = 0; i < rows.size(); i++) {
            for (int j = 0; j < unmatched.size(); j++) {
                AssociationStep.UnmatchedDetection u = unmatched.get(j);
                cost[i][j] = u.open(rows.get(i)) ? cost(rows.get(i), frame, u.detection().box(), u.appearance()) : Double.NaN;
            }
        }
        for (GatedAssignment.Pair p : GatedAssignment.solve(cost)) {
            LostVisitor v = rows.get(p.row());
            out.add(new Recovery(v.id(), unmatched.get(p.col()).index(), p.cost()));
            lost.remove(v.id());
        }
        return out;
    }
}

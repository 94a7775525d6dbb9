package org.visitortracker.core.track;

import org.ejml.simple.SimpleMatrix;
import org.visitortracker.core.model.BoundingBox;

/**
 * Constant-velocity Kalman filter (Kalman 1960) of one box, state
 * {@code [cx, cy, a, h, vcx, vcy, va, vh]} (centre, aspect w/h, height and their rates per frame),
 * measurement {@code [cx, cy, a, h]}.
 *
 * <p>Why not SORT's {@code [x, y, s, r]} (area, aspect, no aspect rate): a walking person's area
 * changes quadratically with distance and SORT's area velocity can drive the predicted area
 * negative (its code has a guard for that); height changes linearly with distance, and the aspect
 * is nearly constant. The noise standard deviations are proportional to the box height, as in
 * Deep SORT (Wojke et al. 2017), so the same parameters suit 640x480 and 1920x1080 sequences
 * and near and far people alike. Departure from Deep SORT: the measurement noise has its own weight,
 * and the aspect is trusted far more (std 0.02 instead of 0.1): Faster R-CNN's aspect is steady, and
 * a sluggish aspect made the written boxes miss the 0.5 IoU of the evaluation. The height may change
 * less per frame than the centre (height-factor 0.3): a person's height changes slowly with distance,
 * while the detector's height jitters.
 */
public final class KalmanBoxFilter {
    private static final int N = 8;
    private final double posWeight;
    private final double velWeight;
    private final double measWeight;
    private final double aspectStd;
    private final double heightFactor;
    private SimpleMatrix x;
    private SimpleMatrix p;
    private static final SimpleMatrix F = transition();
    private static final SimpleMatrix H = measurement();

    /**
     * @param posWeight  process noise std of centre and height per frame, as a fraction of the height
     *                   (Deep SORT: 1/20)
     * @param velWeight  process noise std of the rates per frame, as a fraction of the height (Deep SORT: 1/160)
     * @param measWeight measurement noise std of centre and height, as a fraction of the height
     *                   (Deep SORT uses posWeight)
     * @param aspectStd  measurement noise std of the aspect w/h (Deep SORT: 0.1)
     * @param heightFactor process noise of the height and its rate relative to the centre's (Deep SORT: 1)
     */
    public KalmanBoxFilter(BoundingBox box, double posWeight, double velWeight, double measWeight, double aspectStd,
                           double heightFactor) {
        this.heightFactor = heightFactor;
        this.posWeight = posWeight;
        this.velWeight = velWeight;
        this.measWeight = measWeight;
        this.aspectStd = aspectStd;
        double[] z = toMeasurement(box);
        x = new SimpleMatrix(N, 1);
        for (int i = 0; i < 4; i++) x.set(i, 0, z[i]);
        double h = z[3];
        double[] std = {2 * posWeight * h, 2 * posWeight * h, 1e-2, 2 * posWeight * h,
                10 * velWeight * h, 10 * velWeight * h, 1e-5, 10 * velWeight * h};
        p = diag(std);
    }

    private static SimpleMatrix transition() {
        SimpleMatrix f = SimpleMatrix.identity(N);
        for (int i = 0; i < 4; i++) f.set(i, i + 4, 1);
        return f;
    }

    private static SimpleMatrix measurement() {
        SimpleMatrix h = new SimpleMatrix(4, N);
        for (int i = 0; i < 4; i++) h.set(i, i, 1);
        return h;
    }

    private static SimpleMatrix diag(double[] std) {
        SimpleMatrix m = new SimpleMatrix(std.length, std.length);
        for (int i = 0; i < std.length; i++) m.set(i, i, std[i] * std[i]);
        return m;
    }

    static double[] toMeasurement(BoundingBox b) {
        double h = Math.max(b.height(), 1e-6);
        return new double[]{b.centerX(), b.centerY(), b.width() / h, h};
    }

    /** Advance one frame. */
    public void predict() {
        double h = Math.max(x.get(3), 1);
        double[] std = {posWeight * h, posWeight * h, 1e-2, heightFactor * posWeight * h,
                velWeight * h, velWeight * h, 1e-5, heightFactor * velWeight * h};
        x = F.mult(x);
        p = F.mult(p).mult(F.transpose()).plus(diag(std));
        // A box cannot shrink through zero; stop the shrinking instead of flipping it.
        if (x.get(3) < 1) { x.set(3, 1); x.set(7, 0); }
        if (x.get(2) < 1e-3) { x.set(2, 1e-3); x.set(6, 0); }
    }

    public void update(BoundingBox box) {
        update(box, 1);
    }

    /**
     * Update with the measurement noise std of the size (aspect and height) multiplied by {@code sizeNoiseScale}:
     * a detector's less confident boxes are worse in size far more than in position (Faster R-CNN on MOT15:
     * height error std 0.22 h below score 0.9 against 0.12 h above, centre 0.07 h against 0.05 h).
     */
    public void update(BoundingBox box, double sizeNoiseScale) {
        double[] zArr = toMeasurement(box);
        SimpleMatrix z = new SimpleMatrix(4, 1);
        for (int i = 0; i < 4; i++) z.set(i, 0, zArr[i]);
        double h = Math.max(x.get(3), 1);
        SimpleMatrix r = diag(new double[]{measWeight * h, measWeight * h, sizeNoiseScale * aspectStd,
                sizeNoiseScale * measWeight * h});
        SimpleMatrix s = H.mult(p).mult(H.transpose()).plus(r);
        SimpleMatrix k = p.mult(H.transpose()).mult(s.invert());
        x = x.plus(k.mult(z.minus(H.mult(x))));
        p = SimpleMatrix.identity(N).minus(k.mult(H)).mult(p);
    }

    /** Replace the position and size, keep a velocity estimate (pixels per frame of the centre). */
    public void reset(BoundingBox box, double vx, double vy) {
        KalmanBoxFilter fresh = new KalmanBoxFilter(box, posWeight, velWeight, measWeight, aspectStd, heightFactor);
        x = fresh.x;
        p = fresh.p;
        x.set(4, vx);
        x.set(5, vy);
    }

    public BoundingBox box() {
        double h = Math.max(x.get(3), 0);
        double w = Math.max(x.get(2), 0) * h;
        return new BoundingBox(x.get(0) - w / 2, x.get(1) - h / 2, w, h);
    }

    public double vx() { return x.get(4); }
    public double vy() { return x.get(5); }
    public double vh() { return x.get(7); }

    /** Variance of the centre x estimate (pixels^2). */
    public double varianceX() { return p.get(0, 0); }
}

package org.visitortracker.core.analysis;

/**
 * Heading of each visitor (the paper's direction agent): the angle of the least-squares velocity
 * over a short window, in degrees in [0, 360), 0 = +x, counter-clockwise on the ground plane
 * (on the image plane y points down, so 90 = towards the bottom of the picture). NaN while the
 * visitor stands still (slower than {@code minSpeedPerFrame}): a heading from noise is worse than none.
 */
public final class DirectionEstimator {
    private final KinematicsWindow window;
    private final double minSpeedPerFrame;

    public DirectionEstimator(int window, double minSpeedPerFrame) {
        this.window = new KinematicsWindow(window);
        this.minSpeedPerFrame = minSpeedPerFrame;
    }

    public double update(GroundPoint p) {
        window.add(p);
        double[] v = window.velocityPerFrame(p.visitorId());
        if (v == null || Math.hypot(v[0], v[1]) < minSpeedPerFrame) return Double.NaN;
        double deg = Math.toDegrees(Math.atan2(v[1], v[0]));
        return deg < 0 ? deg + 360 : deg;
    }

    public void forget(int visitorId) {
        window.forget(visitorId);
    }
}

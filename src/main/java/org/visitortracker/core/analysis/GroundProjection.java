package org.visitortracker.core.analysis;

/** Image point (pixels) to ground point (metres); a ground-plane homography is the usual one. */
@FunctionalInterface
public interface GroundProjection {
    /** {x, y} on the ground, in metres. */
    double[] toGround(double u, double v);
}

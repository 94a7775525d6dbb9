package org.visitortracker.core.analysis;

/** A visitor's position at a frame: image foot point, and ground point in metres (NaN without a ground model). */
public record GroundPoint(int visitorId, int frame, double imageX, double imageY, double groundX, double groundY) {

    /** The foot point of a tracked box (bottom-centre: on the ground for a standing person), projected where a calibration exists. */
    public static GroundPoint of(org.visitortracker.core.model.TrackedObject t, GroundProjection ground) {
        double u = t.box().footX(), v = t.box().footY();
        if (ground == null) return new GroundPoint(t.visitorId(), t.frame(), u, v, Double.NaN, Double.NaN);
        double[] g = ground.toGround(u, v);
        return new GroundPoint(t.visitorId(), t.frame(), u, v, g[0], g[1]);
    }

    public boolean hasGround() {
        return !Double.isNaN(groundX) && !Double.isNaN(groundY);
    }

    /** Ground coordinates when known, else image coordinates: what speed and direction are computed on. */
    public double planeX() { return hasGround() ? groundX : imageX; }
    public double planeY() { return hasGround() ? groundY : imageY; }
}

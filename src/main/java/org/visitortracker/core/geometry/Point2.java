package org.visitortracker.core.geometry;

/** A point in a plane: image pixels (u right, v down) or ground metres, depending on context. */
public record Point2(double x, double y) {
    public double distance(Point2 o) {
        return Math.hypot(x - o.x, y - o.y);
    }
}

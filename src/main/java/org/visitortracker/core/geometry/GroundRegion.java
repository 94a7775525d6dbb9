package org.visitortracker.core.geometry;

import java.util.List;

/**
 * The monitored area of a site: a polygon on the ground (metres). People whose feet are outside are not
 * the site's visitors (passers-by on a road beyond the fence, the far end of the view where nobody is
 * counted) and are dropped by the detector.
 */
public record GroundRegion(List<Point2> polygon) {

    public GroundRegion {
        if (polygon.size() < 3) throw new IllegalArgumentException("a region needs at least 3 ground points, got " + polygon.size());
        polygon = List.copyOf(polygon);
    }

    /** Even-odd ray casting (W. R. Franklin's pnpoly). */
    public boolean contains(Point2 p) {
        boolean in = false;
        int n = polygon.size();
        for (int i = 0, j = n - 1; i < n; j = i++) {
            Point2 a = polygon.get(i), b = polygon.get(j);
            if ((a.y() > p.y()) != (b.y() > p.y())
                    && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
                in = !in;
            }
        }
        return in;
    }
}

package org.visitortracker.core.track;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Offline refinement: fills the frames a visitor was missing between two sightings of the same id
 * with linearly interpolated boxes. Only gaps of at most {@code maxGap} missing frames are filled.
 * It needs the future sighting, so it is not online; trackers apply it in {@code finish()} when
 * {@code tracker.interpolate=true}.
 */
public final class GapInterpolator {
    private GapInterpolator() {}

    /** The new rows only (the input rows are not repeated). */
    public static List<TrackedObject> fill(List<TrackedObject> rows, int maxGap) {
        Map<Integer, List<TrackedObject>> byId = new TreeMap<>();
        for (TrackedObject t : rows) byId.computeIfAbsent(t.visitorId(), k -> new ArrayList<>()).add(t);
        List<TrackedObject> out = new ArrayList<>();
        for (List<TrackedObject> track : byId.values()) {
            track.sort(Comparator.comparingInt(TrackedObject::frame));
            for (int i = 1; i < track.size(); i++) {
                TrackedObject a = track.get(i - 1), b = track.get(i);
                int gap = b.frame() - a.frame() - 1;
                if (gap < 1 || gap > maxGap) continue;
                for (int f = a.frame() + 1; f < b.frame(); f++) {
                    double s = (double) (f - a.frame()) / (b.frame() - a.frame());
                    BoundingBox p = a.box(), q = b.box();
                    out.add(new TrackedObject(f, a.visitorId(), new BoundingBox(
                            p.x() + s * (q.x() - p.x()), p.y() + s * (q.y() - p.y()),
                            p.width() + s * (q.width() - p.width()), p.height() + s * (q.height() - p.height())),
                            Math.min(a.confidence(), b.confidence())));
                }
            }
        }
        return out;
    }
}

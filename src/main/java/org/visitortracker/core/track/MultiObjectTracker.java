package org.visitortracker.core.track;

import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.List;

/**
 * Online multi-object tracker, one frame at a time, frames strictly increasing.
 *
 * <p>A frame is {@link #associate} (predict and match active tracks), then a
 * {@link LostVisitorSearch} (re-identify lost visitors among the unmatched detections), then
 * {@link #complete} (update matched tracks, revive recovered ones, start new ones, expire old ones).
 * {@link #update} runs the three with the tracker's own search; agents may run the search elsewhere
 * and call the two phases themselves, keeping the search informed of {@code newlyLost} and
 * {@code departed}.
 */
public interface MultiObjectTracker {

    /**
     * @param appearances same order as {@code detections}, or null when no frames are available;
     *                    entries may be null
     */
    AssociationStep associate(int frame, List<Detection> detections, List<ColorHistogram> appearances);

    /** @param recoveries what the search returned for {@code step.unmatched()} */
    TrackerUpdate complete(AssociationStep step, List<Recovery> recoveries);

    /** The search instance {@link #update} uses. */
    LostVisitorSearch search();

    default TrackerUpdate update(int frame, List<Detection> detections, List<ColorHistogram> appearances) {
        AssociationStep step = associate(frame, detections, appearances);
        LostVisitorSearch s = search();
        for (LostVisitor v : step.newlyLost()) s.onLost(v);
        List<Recovery> rec = s.search(frame, step.unmatched());
        TrackerUpdate u = complete(step, rec);
        for (int id : u.departed()) s.forget(id);
        return u;
    }

    /** End of stream: extra result lines (e.g. offline gap filling); online trackers return none. */
    List<TrackedObject> finish();

    /**
     * End of stream, given every line {@code written} so far: the complete result. Online, that is
     * {@code written} and {@link #finish()}'s lines; an offline refinement may also change written lines
     * (smoothing, {@link TrackSmoother}).
     */
    default List<TrackedObject> finish(List<TrackedObject> written) {
        List<TrackedObject> all = new ArrayList<>(written);
        all.addAll(finish());
        return all;
    }
}

package org.visitortracker.core.track;

import org.visitortracker.core.model.TrackedObject;

import java.util.List;
import java.util.Map;

/**
 * What one frame changed.
 *
 * @param frame     the frame
 * @param tracked   confirmed visitors seen in this frame: the MOT results lines of this frame
 * @param born      visitor ids registered in this frame
 * @param lost      visitors that stopped being matched and were handed to the lost-visitor search
 * @param recovered lost visitors given back by the search in this frame
 * @param departed  visitors deleted in this frame (lost for too long, or merged)
 * @param merged    of the departed, those that were a recovered visitor all along (a young id taken over by
 *                  the visitor it turned out to be): id -> that visitor's id. They were registered, but were
 *                  not another person.
 */
public record TrackerUpdate(int frame, List<TrackedObject> tracked, List<Integer> born, List<Integer> lost,
                            List<Integer> recovered, List<Integer> departed, Map<Integer, Integer> merged) {
    public TrackerUpdate {
        tracked = List.copyOf(tracked);
        born = List.copyOf(born);
        lost = List.copyOf(lost);
        recovered = List.copyOf(recovered);
        departed = List.copyOf(departed);
        merged = merged == null ? Map.of() : Map.copyOf(merged);
        if (!departed.containsAll(merged.keySet())) throw new IllegalArgumentException("merged ids must depart: " + merged);
    }

    public TrackerUpdate(int frame, List<TrackedObject> tracked, List<Integer> born, List<Integer> lost,
                         List<Integer> recovered, List<Integer> departed) {
        this(frame, tracked, born, lost, recovered, departed, Map.of());
    }
}

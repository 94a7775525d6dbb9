package org.visitortracker.core.track;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.TrackedObject;

import java.util.List;

/**
 * Snapshot of a visitor at the moment it was lost: everything a search agent needs to find it again
 * without access to the tracker.
 *
 * @param id        visitor id
 * @param lastBox   last observed box
 * @param vx        centre velocity, pixels per frame (x), estimated when lost
 * @param vy        centre velocity, pixels per frame (y)
 * @param lastFrame frame of {@code lastBox}
 * @param model     appearance model, null without frames
 * @param history   recent observed boxes, oldest first
 */
public record LostVisitor(int id, BoundingBox lastBox, double vx, double vy, int lastFrame,
                          ColorHistogram model, List<TrackedObject> history) {
    public LostVisitor {
        history = List.copyOf(history);
    }
}

package org.visitortracker.core.track;

import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;

import java.util.ArrayList;
import java.util.List;

/**
 * Result of the first phase of a frame: active tracks predicted and matched.
 *
 * @param frame       the frame
 * @param detections  all detections of the frame
 * @param appearances same order as detections, or null without frames
 * @param matches     track (internal key) to detection index
 * @param unmatched   detections left for the lost-visitor search and for new tracks
 * @param newlyLost   visitors lost in this frame, to hand to the search
 */
public record AssociationStep(int frame, List<Detection> detections, List<ColorHistogram> appearances,
                              List<Match> matches, List<UnmatchedDetection> unmatched, List<LostVisitor> newlyLost) {

    public AssociationStep {
        detections = List.copyOf(detections);
        appearances = appearances == null ? null : java.util.Collections.unmodifiableList(new ArrayList<>(appearances));
        matches = List.copyOf(matches);
        unmatched = List.copyOf(unmatched);
        newlyLost = List.copyOf(newlyLost);
    }

    /** An active track matched to a detection. {@code trackKey} is internal to the tracker. */
    public record Match(int trackKey, int detectionIndex, double cost) {}

    /**
     * A detection left for the search: one no active track took, or one that only continues an unconfirmed
     * track, or one that continues a young confirmed track ({@code youngTrackStart} = the frame that track
     * started, else null): such a track may be taken over only by a visitor last seen before it started.
     * {@code appearance} is null when unknown.
     */
    public record UnmatchedDetection(int index, Detection detection, ColorHistogram appearance, Integer youngTrackStart) {
        public UnmatchedDetection(int index, Detection detection, ColorHistogram appearance) {
            this(index, detection, appearance, null);
        }

        /** Whether lost visitor {@code v} may be given this detection (not a young track older than its loss). */
        public boolean open(LostVisitor v) {
            return youngTrackStart == null || youngTrackStart > v.lastFrame();
        }
    }

    /**
     * The input rules of {@link MultiObjectTracker#associate}: one frame at a time, frames increasing,
     * appearances (when given) one per detection.
     */
    static void checkInput(AssociationStep pending, int lastFrame, int frame, List<Detection> detections, List<ColorHistogram> appearances) {
        if (pending != null) throw new IllegalStateException("complete() was not called for frame " + pending.frame());
        if (frame <= lastFrame) throw new IllegalArgumentException("frames must increase: " + frame + " after " + lastFrame);
        if (appearances != null && appearances.size() != detections.size()) {
            throw new IllegalArgumentException(appearances.size() + " appearances for " + detections.size() + " detections");
        }
    }

    /** The rule of {@link MultiObjectTracker#complete}: the step of the last {@code associate()}, once. */
    static void checkCompletes(AssociationStep step, AssociationStep pending) {
        if (step == null || step != pending) throw new IllegalStateException("complete() needs the step of the last associate()");
    }
}

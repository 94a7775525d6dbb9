package org.visitortracker.core.track;

/** Builds the tracker {@code tracker.method} names. */
public final class Trackers {
    private Trackers() {}

    /** @param frameRate frames per second of the source (durations in the config are in seconds) */
    public static MultiObjectTracker create(TrackerConfig cfg, double frameRate) {
        return switch (cfg.method()) {
            case VISITOR -> new VisitorTracker(cfg, frameRate);
            case PAPER -> new PaperTracker(cfg);
        };
    }
}

package org.visitortracker.core.analysis;

import org.visitortracker.core.model.EventType;
import org.visitortracker.core.model.VisitorEvent;

import java.util.HashSet;
import java.util.Optional;
import java.util.Set;

/**
 * Walking speed of each visitor and the speed alarm (the paper's speed agent). Speed is metres per
 * second when positions are on the ground plane, else pixels per second. An alarm is raised once
 * a visitor's speed has stayed above the limit for {@code sustainFrames} frames in a row, and re-armed
 * when it falls below {@code limit * rearmRatio}: a runner yields one alarm, not one per frame, and a
 * box that jumps for a frame or two (a detection merging with a neighbour's) yields none.
 */
public final class SpeedEstimator {
    private final KinematicsWindow window;
    private final double fps;
    private final double limit;
    private final double rearmRatio;
    private final int sustainFrames;
    private final Set<Integer> alarmed = new HashSet<>();
    private final java.util.Map<Integer, Integer> above = new java.util.HashMap<>();

    public SpeedEstimator(double fps, int window, double limit, double rearmRatio) {
        this(fps, window, limit, rearmRatio, 1);
    }

    public SpeedEstimator(double fps, int window, double limit, double rearmRatio, int sustainFrames) {
        if (!(fps > 0)) throw new IllegalArgumentException("fps must be > 0");
        this.window = new KinematicsWindow(window);
        this.fps = fps;
        this.limit = limit;
        this.rearmRatio = rearmRatio;
        this.sustainFrames = Math.max(1, sustainFrames);
    }

    public record Reading(int visitorId, int frame, double speed, Optional<VisitorEvent> alarm) {}

    public Reading update(GroundPoint p) {
        window.add(p);
        double[] v = window.velocityPerFrame(p.visitorId());
        double speed = v == null ? 0 : Math.hypot(v[0], v[1]) * fps;
        Optional<VisitorEvent> alarm = Optional.empty();
        int run = speed > limit ? above.merge(p.visitorId(), 1, Integer::sum) : 0;
        if (speed <= limit) above.remove(p.visitorId());
        if (run >= sustainFrames && alarmed.add(p.visitorId())) {
            alarm = Optional.of(new VisitorEvent(EventType.SPEED_ALARM, p.visitorId(), p.frame(), speed,
                    String.format(java.util.Locale.ROOT, "speed %.2f above limit %.2f", speed, limit)));
        } else if (speed < limit * rearmRatio) {
            alarmed.remove(p.visitorId());
        }
        return new Reading(p.visitorId(), p.frame(), speed, alarm);
    }

    public void forget(int visitorId) {
        window.forget(visitorId);
        alarmed.remove(visitorId);
        above.remove(visitorId);
    }
}

package org.visitortracker.agents;

import org.visitortracker.core.analysis.GroundPoint;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.track.AssociationStep;
import org.visitortracker.core.track.LostVisitor;
import org.visitortracker.core.track.Recovery;
import org.visitortracker.core.track.TrackerUpdate;

import java.util.List;
import java.util.Map;

/** Contents of our messages (JSON through {@link AclCodec}); docs/protocol.md describes each. */
public final class Messages {
    private Messages() {}

    /** Header of a {@link Protocol#FRAME} envelope; payloads: BGR pixels, mask (both absent without pixels). */
    public record FrameHeader(int frame, int width, int height, double motionFraction) {}

    /** Header of an {@link Protocol#ASSOCIATE} envelope; payloads: BGR pixels, mask. {@code last}: end of stream. */
    public record AssociateHeader(int frame, int width, int height, List<Detection> detections, boolean last) {}

    public record SearchRequest(int frame, List<LostVisitor> newlyLost, List<Integer> forget,
                                List<AssociationStep.UnmatchedDetection> unmatched) {}

    public record SearchReply(int frame, List<Recovery> recoveries) {}

    /** {@code last}: the tracker's end-of-stream lines (offline refinement), after every frame. */
    public record Tracks(TrackerUpdate update, boolean last) {}

    public record Positions(int frame, List<GroundPoint> points, List<Integer> departed) {}

    /** One quantity ("speed", "direction" or "depth") of every visitor in a frame; NaN = unknown. */
    public record Kinematics(int frame, String quantity, Map<Integer, Double> values) {}

    public record VisitorState(int visitorId, int firstFrame, int lastFrame, double imageX, double imageY,
                               double groundX, double groundY, double speed, double direction, int pathPoints) {}
}

package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.analysis.GroundPoint;
import org.visitortracker.core.analysis.GroundProjection;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * The paper's position agent: each identified visitor's position, as the foot point of its box
 * (bottom-centre, on the ground for a standing person) and, with a ground-plane calibration, in metres.
 */
public class PositionAgent extends VtAgent {
    static final Set<String> SINKS = Set.of(Protocol.SVC_SPEED, Protocol.SVC_DIRECTION, Protocol.SVC_DEPTH,
            Protocol.SVC_TRACKING, Protocol.SVC_PREDICTION);
    private GroundProjection ground;
    private long points;

    @Override
    protected String serviceType() { return Protocol.SVC_POSITION; }

    @Override
    protected Set<String> upstreamTypes() { return Set.of(Protocol.SVC_CONTROL); }

    @Override
    protected Set<String> downstreamTypes() { return SINKS; }

    @Override
    protected void onStart() {
        ground = ctx.factory().groundProjection();
        handle(Protocol.TRACKS, this::onTracks);
    }

    private void onTracks(ACLMessage m) {
        Messages.Tracks t = AclCodec.readJson(m, Messages.Tracks.class);
        if (t.last()) return; // end-of-stream lines are for the results file only
        List<GroundPoint> pts = new ArrayList<>();
        for (TrackedObject o : t.update().tracked()) pts.add(GroundPoint.of(o, ground));
        points += pts.size();
        ACLMessage out = messageTo(ACLMessage.INFORM, Protocol.POSITIONS, SINKS);
        AclCodec.writeJson(out, new Messages.Positions(t.update().frame(), pts, t.update().departed()));
        deliver(out);
    }

    @Override
    protected java.util.Map<String, Object> statistics() {
        return java.util.Map.of("positions", points, "ground_plane", ground != null);
    }
}

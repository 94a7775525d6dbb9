package org.visitortracker.agents;

import jade.core.AID;
import jade.lang.acl.ACLMessage;
import org.visitortracker.core.analysis.GroundPoint;
import org.visitortracker.core.model.EventType;
import org.visitortracker.core.model.PathPoint;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.core.model.VisitorEvent;
import org.visitortracker.mot.MotFile;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/**
 * The paper's tracking agent: keeps each visitor's path. For every frame it joins the positions
 * (position agent) with speed, direction and depth (their agents) into path points, stores them in H2,
 * sends each to the visitor's own agent and to subscribers ({@code SUBSCRIBE vt-path}); at the end it
 * writes the MOTChallenge results file.
 */
public class TrackingAgent extends VtAgent {
    private static final Set<String> QUANTITIES = Set.of("speed", "direction", "depth");

    private final List<TrackedObject> results = new ArrayList<>();
    private final TreeMap<Integer, Join> joins = new TreeMap<>();
    private final Set<Integer> departedVisitors = new HashSet<>();
    private long pathPoints;
    private int lostEvents;
    private int recoveredEvents;

    private static final class Join {
        Messages.Positions positions;
        final Map<String, Map<Integer, Double>> kinematics = new HashMap<>();

        boolean complete() {
            return positions != null && kinematics.keySet().containsAll(QUANTITIES);
        }
    }

    @Override
    protected String serviceType() { return Protocol.SVC_TRACKING; }

    @Override
    protected Set<String> upstreamTypes() {
        return Set.of(Protocol.SVC_CONTROL, Protocol.SVC_POSITION, Protocol.SVC_SPEED, Protocol.SVC_DIRECTION, Protocol.SVC_DEPTH);
    }

    @Override
    protected Set<String> publishedOntologies() { return Set.of(Protocol.PATH); }

    @Override
    protected void onStart() {
        handle(Protocol.TRACKS, this::onTracks);
        handle(Protocol.POSITIONS, m -> {
            Messages.Positions p = AclCodec.readJson(m, Messages.Positions.class);
            join(p.frame()).positions = p;
            drain();
        });
        handle(Protocol.KINEMATICS, m -> {
            Messages.Kinematics k = AclCodec.readJson(m, Messages.Kinematics.class);
            join(k.frame()).kinematics.put(k.quantity(), k.values());
            drain();
        });
    }

    private Join join(int frame) {
        return joins.computeIfAbsent(frame, f -> new Join());
    }

    private void onTracks(ACLMessage m) {
        Messages.Tracks t = AclCodec.readJson(m, Messages.Tracks.class);
        results.addAll(t.update().tracked());
        if (t.last()) return;
        var store = ctx.store();
        int frame = t.update().frame();
        for (int id : t.update().lost()) {
            lostEvents++;
            if (store != null) store.addEvent(new VisitorEvent(EventType.LOST, id, frame, Double.NaN, "lost; handed to search"));
        }
        for (int id : t.update().recovered()) {
            recoveredEvents++;
            if (store != null) store.addEvent(new VisitorEvent(EventType.RECOVERED, id, frame, Double.NaN, "found again by search"));
        }
        departedVisitors.addAll(t.update().departed());
    }

    private void drain() {
        while (!joins.isEmpty() && joins.firstEntry().getValue().complete()) {
            Join j = joins.pollFirstEntry().getValue();
            for (GroundPoint g : j.positions.points()) {
                PathPoint p = new PathPoint(g.visitorId(), g.frame(), g.imageX(), g.imageY(), g.groundX(), g.groundY(),
                        value(j, "speed", g.visitorId()), value(j, "direction", g.visitorId()), value(j, "depth", g.visitorId()));
                pathPoints++;
                if (ctx.store() != null) ctx.store().addPathPoint(p);
                if (ctx.factory().analysis().visitorAgents() && !departedVisitors.contains(p.visitorId())) {
                    ACLMessage m = message(ACLMessage.INFORM, Protocol.PATH, new AID(VisitorAgent.nameOf(p.visitorId()), AID.ISLOCALNAME));
                    AclCodec.writeJson(m, p);
                    deliver(m);
                }
                publish(Protocol.PATH, p);
            }
        }
    }

    private static double value(Join j, String q, int id) {
        Double v = j.kinematics.get(q).get(id);
        return v == null ? Double.NaN : v;
    }

    @Override
    protected void onEnd(Runnable done) {
        List<TrackedObject> written = List.copyOf(results);
        var store = ctx.store();
        offload(() -> {
            // the offline refinement, if configured, runs here, off the agent's thread
            List<TrackedObject> lines = ctx.factory().refine(written);
            if (ctx.resultsFile() != null) MotFile.writeResults(ctx.resultsFile(), lines);
            if (store != null) store.flush().join();
            return lines.size();
        }, n -> done.run());
    }

    @Override
    protected Map<String, Object> statistics() {
        return Map.of("results_lines", results.size(), "path_points", pathPoints, "lost", lostEvents,
                "recovered", recoveredEvents, "unjoined_frames", joins.size());
    }
}

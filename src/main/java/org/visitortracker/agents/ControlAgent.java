package org.visitortracker.agents;

import jade.core.AID;
import jade.lang.acl.ACLMessage;
import jade.wrapper.StaleProxyException;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.track.TrackerUpdate;
import org.visitortracker.pipeline.FrameData;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.pipeline.Stages;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The paper's control agent: finds the moving objects of each frame (contours of the foreground, or
 * the configured detector), sends them to the histogram agent for identification, and passes the
 * identified visitors to the position, count, tracking and prediction agents; creates one visitor agent
 * per registered visitor and removes it when the visitor leaves; receives speed alarms. It also
 * collects every role's {@code vt-done} and completes the run.
 */
public class ControlAgent extends VtAgent {
    /** Roles whose DONE completes the run. */
    static final Set<String> ROLES = Set.of(Protocol.SVC_MOTION, Protocol.SVC_CONTROL, Protocol.SVC_HISTOGRAM,
            Protocol.SVC_SEARCH, Protocol.SVC_POSITION, Protocol.SVC_DIRECTION, Protocol.SVC_DEPTH, Protocol.SVC_SPEED,
            Protocol.SVC_COUNT, Protocol.SVC_TRACKING, Protocol.SVC_PREDICTION);
    private static final Set<String> TRACK_SINKS = Set.of(Protocol.SVC_POSITION, Protocol.SVC_COUNT, Protocol.SVC_TRACKING);

    private Stages.ObjectStage objects;
    private final Deque<Integer> inFlight = new ArrayDeque<>();
    private final Map<String, Map<String, Object>> reports = new HashMap<>();
    private final Set<Integer> visitorAgents = new HashSet<>();
    private Runnable endDone;
    private boolean finalSent;
    private int framesDone;
    private int alarms;
    private int visitorsTotal;
    private int present;
    private int visitorAgentsCreated;

    @Override
    protected String serviceType() { return Protocol.SVC_CONTROL; }

    @Override
    protected Set<String> peerTypes() {
        return Set.of(Protocol.SVC_HISTOGRAM, Protocol.SVC_POSITION, Protocol.SVC_COUNT, Protocol.SVC_TRACKING);
    }

    @Override
    protected Set<String> upstreamTypes() { return Set.of(Protocol.SVC_MOTION); }

    @Override
    protected Set<String> downstreamTypes() {
        return Set.of(Protocol.SVC_HISTOGRAM, Protocol.SVC_POSITION, Protocol.SVC_COUNT, Protocol.SVC_TRACKING);
    }

    @Override
    protected Set<String> publishedOntologies() { return Set.of(Protocol.ALARM); }

    @Override
    protected void onStart() {
        objects = ctx.factory().newObjectStage();
        handle(Protocol.FRAME, this::onFrame);
        handle(Protocol.ASSOCIATE, this::onAssociated);
        handle(Protocol.ALARM, this::onAlarm);
        handle(Protocol.DONE, this::onDone);
    }

    private void onFrame(ACLMessage m) {
        AclCodec.Envelope<Messages.FrameHeader> e = AclCodec.readEnvelope(m, Messages.FrameHeader.class, 2);
        Messages.FrameHeader h = e.header();
        FrameData data = new FrameData(h.frame(), h.width(), h.height(), e.payloads()[0], e.payloads()[1], h.motionFraction());
        inFlight.addLast(h.frame());
        offload(() -> objects.detect(data), dets -> requestAssociation(data, dets));
    }

    private void requestAssociation(FrameData data, List<Detection> dets) {
        ACLMessage req = message(ACLMessage.REQUEST, Protocol.ASSOCIATE, peer(Protocol.SVC_HISTOGRAM));
        AclCodec.writeEnvelope(req, new Messages.AssociateHeader(data.frame(), data.width(), data.height(), dets, false),
                data.bgr(), data.mask());
        deliver(req);
    }

    private void onAssociated(ACLMessage m) {
        Messages.Tracks t = AclCodec.readJson(m, Messages.Tracks.class);
        TrackerUpdate u = t.update();
        ACLMessage out = messageTo(ACLMessage.INFORM, Protocol.TRACKS, TRACK_SINKS);
        AclCodec.writeJson(out, t);
        deliver(out);
        if (t.last()) {
            Runnable r = endDone;
            endDone = null;
            if (r != null) r.run();
            return;
        }
        visitorsTotal += u.born().size() - u.merged().size();
        present += u.born().size() - u.departed().size();
        manageVisitorAgents(u);
        inFlight.removeFirst();
        framesDone++;
        deliver(message(ACLMessage.INFORM, Protocol.FRAME_DONE, peer(Protocol.SVC_MOTION)));
        ctx.progress(new RunContext.Progress(u.frame(), present, visitorsTotal));
        maybeSendFinal();
    }

    private void manageVisitorAgents(TrackerUpdate u) {
        var a = ctx.factory().analysis();
        if (!a.visitorAgents()) return;
        for (int id : u.departed()) {
            if (visitorAgents.remove(id)) {
                deliver(message(ACLMessage.REQUEST, Protocol.DEPART, new AID(VisitorAgent.nameOf(id), AID.ISLOCALNAME)));
            }
        }
        for (int id : u.born()) {
            if (visitorAgents.size() >= a.visitorAgentsMax()) break;
            try {
                getContainerController().createNewAgent(VisitorAgent.nameOf(id), VisitorAgent.class.getName(),
                        new Object[] {ctx, id}).start();
                visitorAgents.add(id);
                visitorAgentsCreated++;
            } catch (StaleProxyException e) {
                fail(e);
            }
        }
    }

    private void onAlarm(ACLMessage m) {
        alarms++;
        var alarm = AclCodec.readJson(m, org.visitortracker.core.model.VisitorEvent.class);
        // Stored here, not by the speed agent: control lives with the H2 store, the speed agent may not.
        if (ctx.store() != null) ctx.store().addEvent(alarm);
        publish(Protocol.ALARM, alarm);
    }

    @Override
    protected void onEnd(Runnable done) {
        endDone = done;
        maybeSendFinal();
    }

    /** After the last frame is identified: ask the tracker for its end-of-stream lines, then end downstream. */
    private void maybeSendFinal() {
        if (endDone == null || finalSent || !inFlight.isEmpty()) return;
        finalSent = true;
        ACLMessage req = message(ACLMessage.REQUEST, Protocol.ASSOCIATE, peer(Protocol.SVC_HISTOGRAM));
        AclCodec.writeEnvelope(req, new Messages.AssociateHeader(-1, 0, 0, List.of(), true), null, null);
        deliver(req);
    }

    private void onDone(ACLMessage m) {
        VtAgent.DoneReport r = AclCodec.readJson(m, VtAgent.DoneReport.class);
        reports.put(r.role(), r.statistics());
        if (reports.keySet().containsAll(ROLES)) {
            for (int id : visitorAgents) {
                deliver(message(ACLMessage.REQUEST, Protocol.DEPART, new AID(VisitorAgent.nameOf(id), AID.ISLOCALNAME)));
            }
            ctx.complete(reports);
        }
    }

    @Override
    protected Map<String, Object> statistics() {
        return Map.of("frames", framesDone, "speed_alarms", alarms, "visitor_agents_created", visitorAgentsCreated);
    }

    @Override
    protected void takeDown() {
        if (objects != null) objects.close();
        super.takeDown();
    }
}

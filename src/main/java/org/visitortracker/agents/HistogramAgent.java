package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.track.AssociationStep;
import org.visitortracker.core.track.MultiObjectTracker;
import org.visitortracker.core.track.Recovery;
import org.visitortracker.core.track.TrackerUpdate;
import org.visitortracker.pipeline.FrameData;
import org.visitortracker.pipeline.Stages;
import org.visitortracker.store.VisitorStore;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The paper's histogram agent: computes each object's colour histogram and decides, against the
 * stored visitors, whether it is a known visitor or a new one (the configured tracker: the paper's
 * histogram threshold, or ours with motion and appearance). Objects no active visitor takes go to the
 * search agent, which may give a lost visitor's identity back; new visitors are registered in H2.
 * Frames are identified strictly in order: a frame waits in {@code queue} while the previous one is
 * with the search agent.
 */
public class HistogramAgent extends VtAgent {
    private Stages.AppearanceStage appearance;
    private MultiObjectTracker tracker;
    private final Deque<ACLMessage> queue = new ArrayDeque<>();
    private final List<Integer> toForget = new ArrayList<>();
    private boolean busy;
    private int born;
    private int merged;
    private int lost;
    private int recovered;

    private record Pending(ACLMessage request, AssociationStep step) {}

    @Override
    protected String serviceType() { return Protocol.SVC_HISTOGRAM; }

    @Override
    protected Set<String> peerTypes() { return Set.of(Protocol.SVC_SEARCH); }

    @Override
    protected Set<String> upstreamTypes() { return Set.of(Protocol.SVC_CONTROL); }

    @Override
    protected Set<String> downstreamTypes() { return Set.of(Protocol.SVC_SEARCH); }

    @Override
    protected void onStart() {
        appearance = ctx.factory().newAppearanceStage();
        tracker = ctx.factory().newTracker();
        handle(Protocol.ASSOCIATE, m -> {
            queue.addLast(m);
            next();
        });
    }

    private void next() {
        if (busy || queue.isEmpty()) return;
        busy = true;
        ACLMessage m = queue.removeFirst();
        AclCodec.Envelope<Messages.AssociateHeader> e = AclCodec.readEnvelope(m, Messages.AssociateHeader.class, 2);
        Messages.AssociateHeader h = e.header();
        if (h.last()) {
            offload(tracker::finish, lines -> {
                ACLMessage r = reply(m, ACLMessage.INFORM);
                AclCodec.writeJson(r, new Messages.Tracks(new TrackerUpdate(-1, lines, List.of(), List.of(), List.of(), List.of()), true));
                deliver(r);
                busy = false;
                next();
            });
            return;
        }
        FrameData data = new FrameData(h.frame(), h.width(), h.height(), e.payloads()[0], e.payloads()[1], 0);
        offload(() -> {
            List<ColorHistogram> hists = appearance.histograms(data, h.detections());
            return tracker.associate(h.frame(), h.detections(), hists);
        }, step -> askSearch(m, step));
    }

    private void askSearch(ACLMessage request, AssociationStep step) {
        lost += step.newlyLost().size();
        ACLMessage q = message(ACLMessage.REQUEST, Protocol.SEARCH, peer(Protocol.SVC_SEARCH));
        AclCodec.writeJson(q, new Messages.SearchRequest(step.frame(), step.newlyLost(), List.copyOf(toForget), step.unmatched()));
        toForget.clear();
        String conv = q.getConversationId();
        Pending p = new Pending(request, step);
        // The reply is matched by conversation id, so nothing else this agent receives meanwhile is lost.
        handle(Protocol.SEARCH, r -> {
            if (!conv.equals(r.getConversationId())) {
                fail(new IllegalStateException("search reply out of order: " + r.getConversationId()));
                return;
            }
            Messages.SearchReply reply = AclCodec.readJson(r, Messages.SearchReply.class);
            complete(p, reply.recoveries());
        });
        deliver(q);
    }

    private void complete(Pending p, List<Recovery> recoveries) {
        offload(() -> tracker.complete(p.step(), recoveries), u -> {
            recovered += u.recovered().size();
            born += u.born().size();
            merged += u.merged().size();
            toForget.addAll(u.departed());
            register(p.step(), u);
            ACLMessage r = reply(p.request(), ACLMessage.INFORM);
            AclCodec.writeJson(r, new Messages.Tracks(u, false));
            deliver(r);
            busy = false;
            next();
        });
    }

    /** New visitors go to H2 with the histogram they were first seen with: the paper's stored visitor histograms. */
    private void register(AssociationStep step, TrackerUpdate u) {
        VisitorStore store = ctx.store();
        if (store == null) return;
        for (int id : u.born()) {
            ColorHistogram h = org.visitortracker.pipeline.SingleThreadRunner.firstHistogram(step.detections(), step.appearances(), u, id);
            store.upsertVisitor(id, u.frame(), u.frame(), h);
        }
        for (int id : u.departed()) {
            store.upsertVisitor(id, u.frame(), u.frame(), null);
        }
    }

    @Override
    protected Map<String, Object> statistics() {
        // Distinct visitors: an id merged into the visitor it turned out to be was not another person.
        return Map.of("visitors_total", born - merged, "visitors_merged", merged, "lost", lost, "recovered", recovered);
    }
}

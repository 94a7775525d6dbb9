package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.analysis.VisitorCounter;
import org.visitortracker.core.model.EventType;
import org.visitortracker.core.model.VisitorEvent;
import org.visitortracker.core.track.TrackerUpdate;

import java.util.Map;
import java.util.Set;

/**
 * The paper's count agent: visitors present at any time, arrivals and departures. Subscribers
 * ({@code SUBSCRIBE vt-count}) get an INFORM whenever the count changes; arrivals and departures go
 * to H2 as events.
 */
public class CountAgent extends VtAgent {
    private final VisitorCounter counter = new VisitorCounter();
    private int lastPublished = -1;

    @Override
    protected String serviceType() { return Protocol.SVC_COUNT; }

    @Override
    protected Set<String> upstreamTypes() { return Set.of(Protocol.SVC_CONTROL); }

    @Override
    protected Set<String> publishedOntologies() { return Set.of(Protocol.COUNT); }

    @Override
    protected void onStart() {
        handle(Protocol.TRACKS, this::onTracks);
        handle(Protocol.COUNT, m -> {
            if (m.getPerformative() == ACLMessage.QUERY_REF) {
                ACLMessage r = reply(m, ACLMessage.INFORM);
                AclCodec.writeJson(r, new VisitorCounter.Count(-1, counter.present(), counter.arrivals(),
                        counter.departures(), counter.maxPresent()));
                deliver(r);
            }
        });
    }

    private void onTracks(ACLMessage m) {
        Messages.Tracks t = AclCodec.readJson(m, Messages.Tracks.class);
        if (t.last()) return;
        TrackerUpdate u = t.update();
        VisitorCounter.Count c = counter.update(u.frame(), u.born(), u.departed());
        if (ctx.store() != null) {
            for (int id : u.born()) ctx.store().addEvent(new VisitorEvent(EventType.ARRIVAL, id, u.frame(), c.present(), "arrived"));
            for (int id : u.departed()) ctx.store().addEvent(VisitorEvent.departure(id, u.frame(), c.present(), u.merged().get(id)));
        }
        if (c.present() != lastPublished) {
            lastPublished = c.present();
            publish(Protocol.COUNT, c);
        }
    }

    @Override
    protected Map<String, Object> statistics() {
        return Map.of("visitors_present_max", counter.maxPresent(), "frame_of_max", counter.frameOfMax(),
                "arrivals", counter.arrivals(), "departures", counter.departures(), "present_at_end", counter.present());
    }
}

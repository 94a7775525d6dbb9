package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.analysis.GroundPoint;
import org.visitortracker.core.analysis.SpeedEstimator;
import org.visitortracker.core.model.VisitorEvent;

import java.util.Map;
import java.util.Set;

/**
 * The paper's speed agent: each visitor's speed (m/s on the ground plane, else px/s); above the
 * configured limit an alarm goes to the control agent and to subscribers, and an event to H2.
 */
public class SpeedAgent extends KinematicsAgent {
    private SpeedEstimator speed;
    private int alarms;

    @Override
    protected String serviceType() { return Protocol.SVC_SPEED; }

    @Override
    protected Set<String> publishedOntologies() { return Set.of(Protocol.ALARM); }

    @Override
    protected void onStart() {
        speed = ctx.factory().newSpeedEstimator();
        super.onStart();
    }

    @Override
    protected String quantity() { return "speed"; }

    @Override
    protected double measure(GroundPoint p) {
        SpeedEstimator.Reading r = speed.update(p);
        r.alarm().ifPresent(this::raise);
        return r.speed();
    }

    private void raise(VisitorEvent alarm) {
        alarms++;
        ACLMessage m = message(ACLMessage.INFORM, Protocol.ALARM, peer(Protocol.SVC_CONTROL));
        AclCodec.writeJson(m, alarm);
        deliver(m);
        publish(Protocol.ALARM, alarm);
    }

    @Override
    protected void forget(int visitorId) { speed.forget(visitorId); }

    @Override
    protected Map<String, Object> statistics() { return Map.of("speed_alarms", alarms); }
}

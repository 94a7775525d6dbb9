package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.analysis.GroundPoint;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Set;

/** Speed, direction and depth agents share this shape: positions in, one quantity per visitor out to tracking. */
abstract class KinematicsAgent extends VtAgent {
    @Override
    protected Set<String> upstreamTypes() { return Set.of(Protocol.SVC_POSITION); }

    @Override
    protected Set<String> downstreamTypes() { return Set.of(Protocol.SVC_TRACKING); }

    protected abstract String quantity();

    protected abstract double measure(GroundPoint p);

    protected abstract void forget(int visitorId);

    @Override
    protected void onStart() {
        handle(Protocol.POSITIONS, this::onPositions);
    }

    private void onPositions(ACLMessage m) {
        Messages.Positions p = AclCodec.readJson(m, Messages.Positions.class);
        Map<Integer, Double> values = new LinkedHashMap<>();
        for (GroundPoint g : p.points()) values.put(g.visitorId(), measure(g));
        for (int id : p.departed()) forget(id);
        ACLMessage out = messageTo(ACLMessage.INFORM, Protocol.KINEMATICS, Set.of(Protocol.SVC_TRACKING));
        AclCodec.writeJson(out, new Messages.Kinematics(p.frame(), quantity(), values));
        deliver(out);
    }
}

package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.model.PathPoint;

/**
 * One agent per registered visitor (the paper's "an agent for each visitor"): it follows its visitor's
 * path points and answers {@code QUERY_REF vt-visitor-state} with where the visitor is, how fast and
 * which way they go. Created by the control agent on registration, deleted on departure; switched off
 * for crowded scenes with {@code analysis.visitor-agents=false}.
 */
public class VisitorAgent extends VtAgent {
    private int visitorId;
    private PathPoint first;
    private PathPoint last;
    private int points;

    public static String nameOf(int visitorId) {
        return "visitor-" + visitorId;
    }

    @Override
    protected String serviceType() { return Protocol.SVC_VISITOR; }

    @Override
    protected boolean takesPartInDataflow() { return false; }

    @Override
    protected void onStart() {
        visitorId = (Integer) getArguments()[1];
        handle(Protocol.PATH, m -> {
            PathPoint p = AclCodec.readJson(m, PathPoint.class);
            if (first == null) first = p;
            last = p;
            points++;
        });
        handle(Protocol.VISITOR_STATE, m -> {
            ACLMessage r = reply(m, ACLMessage.INFORM);
            AclCodec.writeJson(r, state());
            deliver(r);
        });
        handle(Protocol.DEPART, m -> doDelete());
    }

    Messages.VisitorState state() {
        if (last == null) {
            return new Messages.VisitorState(visitorId, -1, -1, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, 0);
        }
        return new Messages.VisitorState(visitorId, first.frame(), last.frame(), last.imageX(), last.imageY(),
                last.groundX(), last.groundY(), last.speed(), last.direction(), points);
    }
}

package org.visitortracker.agents;

import jade.core.AID;
import jade.core.Agent;
import jade.core.behaviours.CyclicBehaviour;
import jade.lang.acl.ACLMessage;

import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * An agent "written by someone else": it knows only docs/protocol.md. It subscribes to counts, alarms
 * and paths, and on request (O2A) asks the count agent for the current count.
 */
public class ProbeAgent extends Agent {
    public static final class Record {
        public final Map<String, AtomicInteger> informs = new ConcurrentHashMap<>();
        public final Map<String, AtomicInteger> agrees = new ConcurrentHashMap<>();
        public final CompletableFuture<String> countReply = new CompletableFuture<>();
    }

    @Override
    protected void setup() {
        Record rec = (Record) getArguments()[0];
        setEnabledO2ACommunication(true, 0);
        subscribe("count", Protocol.COUNT);
        subscribe("speed", Protocol.ALARM);
        subscribe("control", Protocol.ALARM);
        subscribe("tracking", Protocol.PATH);
        addBehaviour(new CyclicBehaviour() {
            @Override
            public void action() {
                Object o = getO2AObject();
                if (o != null) {
                    ACLMessage q = new ACLMessage(ACLMessage.QUERY_REF);
                    q.addReceiver(new AID("count", AID.ISLOCALNAME));
                    q.setOntology(Protocol.COUNT);
                    q.setConversationId("probe-count");
                    q.setReplyWith("probe-count-1");
                    send(q);
                }
                ACLMessage m = receive();
                if (m == null) {
                    if (o == null) block();
                    return;
                }
                if (m.getPerformative() == ACLMessage.AGREE) {
                    rec.agrees.computeIfAbsent(m.getSender().getLocalName() + ":" + m.getOntology(), k -> new AtomicInteger()).incrementAndGet();
                } else if (m.getPerformative() == ACLMessage.INFORM && "probe-count".equals(m.getConversationId())) {
                    rec.countReply.complete(m.getContent());
                } else if (m.getPerformative() == ACLMessage.INFORM && m.getOntology() != null) {
                    rec.informs.computeIfAbsent(m.getOntology(), k -> new AtomicInteger()).incrementAndGet();
                }
            }
        });
    }

    private void subscribe(String agent, String ontology) {
        ACLMessage s = new ACLMessage(ACLMessage.SUBSCRIBE);
        s.addReceiver(new AID(agent, AID.ISLOCALNAME));
        s.setOntology(ontology);
        s.setConversationId("probe-" + agent + "-" + ontology);
        s.setReplyWith("probe-" + agent + "-" + ontology + "-r");
        send(s);
    }
}

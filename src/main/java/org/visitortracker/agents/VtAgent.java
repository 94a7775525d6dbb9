package org.visitortracker.agents;

import jade.core.AID;
import jade.core.Agent;
import jade.core.behaviours.CyclicBehaviour;
import jade.domain.DFService;
import jade.domain.FIPAAgentManagement.FIPAManagementVocabulary;
import jade.domain.FIPAAgentManagement.DFAgentDescription;
import jade.domain.FIPAAgentManagement.ServiceDescription;
import jade.domain.FIPAException;
import jade.lang.acl.ACLMessage;
import jade.lang.acl.MessageTemplate;
import jade.proto.AchieveREInitiator;
import jade.proto.SubscriptionInitiator;
import org.visitortracker.pipeline.RunContext;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;

/**
 * What every Visitor Tracker agent shares, so each role class only decodes, calls the core and sends:
 * <ul>
 *   <li>registration of its role in the DF, and peers found through a DF subscription (no polling,
 *   no blocking search);</li>
 *   <li>dispatch of our messages by ontology (JADE's own protocols are left alone);</li>
 *   <li>{@link #offload}: heavy work runs on the agent's private worker thread and its result comes
 *   back to the agent thread through the O2A queue, in submission order, so the agent keeps answering
 *   messages while it computes;</li>
 *   <li>subscriptions of other agents (SUBSCRIBE / CANCEL) to what it publishes;</li>
 *   <li>dataflow termination: when {@code END} has come from every upstream role the agent flushes,
 *   passes {@code END} downstream and reports {@code DONE} with its statistics to the control agent.</li>
 * </ul>
 */
public abstract class VtAgent extends Agent {
    private static final AtomicLong CONVERSATIONS = new AtomicLong();

    protected RunContext ctx;
    private final Map<String, AID> peers = new HashMap<>();
    private final Set<String> wanted = new LinkedHashSet<>();
    private final Map<String, Consumer<ACLMessage>> handlers = new HashMap<>();
    private final Map<String, List<AID>> subscribers = new LinkedHashMap<>();
    private final Set<String> endsPending = new LinkedHashSet<>();
    /** Messages that arrived before this agent knew all its peers (an upstream can be faster to find us than we are to find our downstream). */
    private final java.util.ArrayDeque<ACLMessage> deferred = new java.util.ArrayDeque<>();
    private ExecutorService worker;
    private boolean peersReady;
    private boolean ended;

    /** The DF service type of this role. */
    protected abstract String serviceType();

    /** Roles this agent sends to; {@link #onPeersReady()} runs once all are found. */
    protected Set<String> peerTypes() { return Set.of(); }

    /** Roles whose {@code END} this agent waits for before it ends. */
    protected Set<String> upstreamTypes() { return Set.of(); }

    /** Roles this agent passes {@code END} on to. */
    protected Set<String> downstreamTypes() { return Set.of(); }

    /** Ontologies other agents may SUBSCRIBE to here. */
    protected Set<String> publishedOntologies() { return Set.of(); }

    protected void onStart() {}

    /** Roles of the frame dataflow report DONE to the control agent; visitor agents do not. */
    protected boolean takesPartInDataflow() { return true; }

    protected void onPeersReady() {}

    /**
     * Called once when every upstream has ended; call {@code done.run()} (possibly later, after
     * offloaded work) once everything is flushed.
     */
    protected void onEnd(Runnable done) { done.run(); }

    /** Statistics for the run summary, sent with {@code DONE}. */
    protected Map<String, Object> statistics() { return Map.of(); }

    protected void handle(String ontology, Consumer<ACLMessage> handler) {
        handlers.put(ontology, handler);
    }

    @Override
    protected final void setup() {
        try {
            start();
        } catch (RuntimeException | LinkageError e) {
            // JADE would only log it and the run would wait for this role for ever: fail the run instead.
            if (ctx != null) ctx.fail(getLocalName(), e);
            doDelete();
        }
    }

    private void start() {
        Object[] args = getArguments();
        if (args == null || args.length == 0 || !(args[0] instanceof RunContext rc)) {
            throw new IllegalStateException(getLocalName() + " needs a RunContext as first argument");
        }
        ctx = rc;
        setEnabledO2ACommunication(true, 0);
        worker = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, getLocalName() + "-worker");
            t.setDaemon(true);
            return t;
        });
        wanted.addAll(peerTypes());
        wanted.addAll(upstreamTypes());
        wanted.addAll(downstreamTypes());
        if (takesPartInDataflow() && !serviceType().equals(Protocol.SVC_CONTROL)) wanted.add(Protocol.SVC_CONTROL);
        endsPending.addAll(upstreamTypes());
        handle(Protocol.END, this::onEndMessage);
        register();
        addBehaviour(new Dispatcher());
        addBehaviour(new O2ADrain());
        addBehaviour(new UndeliverableSweeper());
        onStart();
        if (wanted.isEmpty()) {
            peersReady = true;
            onPeersReady();
        } else {
            subscribeToDirectory();
        }
    }

    private void register() {
        DFAgentDescription dfd = new DFAgentDescription();
        dfd.setName(getAID());
        ServiceDescription sd = new ServiceDescription();
        sd.setType(serviceType());
        sd.setName(getLocalName());
        sd.addLanguages(Protocol.LANGUAGE);
        dfd.addServices(sd);
        ACLMessage request = DFService.createRequestMessage(this, getDefaultDF(), FIPAManagementVocabulary.REGISTER, dfd, null);
        // FIPA-Request as a behaviour (JADE's DFService.register would block the agent thread for the round trip).
        addBehaviour(new AchieveREInitiator(this, request) {
            @Override
            protected void handleRefuse(ACLMessage refuse) {
                fail(new IllegalStateException(getLocalName() + ": the DF refused the registration: " + refuse.getContent()));
            }

            @Override
            protected void handleFailure(ACLMessage failure) {
                fail(new IllegalStateException(getLocalName() + ": DF registration failed: " + failure.getContent()));
            }

            @Override
            @SuppressWarnings("rawtypes")
            protected void handleAllResultNotifications(java.util.Vector notifications) {
                if (notifications.isEmpty()) fail(new IllegalStateException(getLocalName() + ": the DF never answered the registration"));
            }
        });
    }

    private void subscribeToDirectory() {
        for (String type : wanted) {
            DFAgentDescription template = new DFAgentDescription();
            ServiceDescription sd = new ServiceDescription();
            sd.setType(type);
            template.addServices(sd);
            ACLMessage sub = DFService.createSubscriptionMessage(this, getDefaultDF(), template, null);
            addBehaviour(new SubscriptionInitiator(this, sub) {
                @Override
                protected void handleInform(ACLMessage inform) {
                    try {
                        for (DFAgentDescription d : DFService.decodeNotification(inform.getContent())) {
                            if (d.getAllServices().hasNext()) {
                                peers.putIfAbsent(type, d.getName());
                            }
                        }
                    } catch (FIPAException e) {
                        fail(new IllegalStateException("bad DF notification: " + e.getMessage(), e));
                        return;
                    }
                    checkPeers();
                }
            });
        }
    }

    private void checkPeers() {
        if (!peersReady && peers.keySet().containsAll(wanted)) {
            peersReady = true;
            onPeersReady();
            // what came before every peer was known, in arrival order
            while (!deferred.isEmpty()) dispatch(deferred.removeFirst());
        }
    }

    protected AID peer(String type) {
        AID a = peers.get(type);
        if (a == null) throw new IllegalStateException(getLocalName() + " has no " + type + " peer yet");
        return a;
    }

    protected boolean peersReady() {
        return peersReady;
    }

    /** Every message of ours is counted by ontology in the run context (the message-flow test and the summary read it). */
    protected void deliver(ACLMessage msg) {
        if (ctx != null && msg.getOntology() != null && msg.getOntology().startsWith(Protocol.PREFIX)) {
            ctx.countSent(msg.getOntology());
        }
        super.send(msg);
    }

    /** A new message with a fresh conversation id and reply-with, as every message of ours carries. */
    protected ACLMessage message(int performative, String ontology, AID... receivers) {
        ACLMessage m = new ACLMessage(performative);
        m.setOntology(ontology);
        m.setLanguage(Protocol.LANGUAGE);
        String conv = ontology + "-" + getLocalName() + "-" + CONVERSATIONS.incrementAndGet();
        m.setConversationId(conv);
        m.setReplyWith(conv + "-r");
        for (AID r : receivers) m.addReceiver(r);
        return m;
    }

    protected ACLMessage messageTo(int performative, String ontology, Set<String> types) {
        ACLMessage m = message(performative, ontology);
        for (String t : types) m.addReceiver(peer(t));
        return m;
    }

    /** The reply to {@code request}: same conversation, in-reply-to its reply-with. */
    protected ACLMessage reply(ACLMessage request, int performative) {
        ACLMessage r = request.createReply();
        r.setPerformative(performative);
        r.setLanguage(Protocol.LANGUAGE);
        return r;
    }

    /** Runs {@code work} off the agent thread; {@code then} runs on the agent thread, in submission order. */
    protected <T> void offload(Callable<T> work, Consumer<T> then) {
        worker.submit(() -> {
            Completion<T> c;
            try {
                c = new Completion<>(work.call(), null, then);
            } catch (Throwable t) {
                c = new Completion<>(null, t, then);
            }
            try {
                putO2AObject(c, false);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
    }

    /** Hands an object from another thread (a frame reader) to the agent thread; see {@link #onO2A}. */
    public void post(Object o) {
        try {
            putO2AObject(o, false);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Objects posted from other threads, other than offload completions. */
    protected void onO2A(Object o) {}

    private record Completion<T>(T value, Throwable error, Consumer<T> then) {
        void run(VtAgent a) {
            if (error != null) a.fail(error); else then.accept(value);
        }
    }

    /** A failure of this agent fails the run: the launcher reports it and exits 1. */
    protected void fail(Throwable t) {
        ctx.fail(getLocalName(), t);
    }

    protected void publish(String ontology, Object content) {
        List<AID> subs = subscribers.get(ontology);
        if (subs == null || subs.isEmpty()) return;
        ACLMessage m = message(ACLMessage.INFORM, ontology, subs.toArray(new AID[0]));
        AclCodec.writeJson(m, content);
        deliver(m);
    }

    private void onSubscribe(ACLMessage m) {
        ACLMessage r = reply(m, ACLMessage.AGREE);
        if (!publishedOntologies().contains(m.getOntology())) {
            r.setPerformative(ACLMessage.REFUSE);
            r.setContent("\"" + getLocalName() + " publishes " + publishedOntologies() + "\"");
        } else {
            subscribers.computeIfAbsent(m.getOntology(), k -> new ArrayList<>()).add(m.getSender());
        }
        deliver(r);
    }

    private void onCancel(ACLMessage m) {
        List<AID> subs = subscribers.get(m.getOntology());
        if (subs != null) subs.remove(m.getSender());
    }

    private void onEndMessage(ACLMessage m) {
        String from = typeOf(m.getSender());
        endsPending.remove(from);
        if (endsPending.isEmpty() && !ended) {
            ended = true;
            onEnd(this::endDownstream);
        }
    }

    /** For roles with no upstream (the motion agent): start termination. */
    protected void endNow() {
        if (!ended) {
            ended = true;
            onEnd(this::endDownstream);
        }
    }

    private void endDownstream() {
        if (!downstreamTypes().isEmpty()) {
            deliver(messageTo(ACLMessage.INFORM, Protocol.END, downstreamTypes()));
        }
        ACLMessage done = message(ACLMessage.INFORM, Protocol.DONE);
        done.addReceiver(serviceType().equals(Protocol.SVC_CONTROL) ? getAID() : peer(Protocol.SVC_CONTROL));
        AclCodec.writeJson(done, new DoneReport(serviceType(), statistics()));
        deliver(done);
        ctx.agentEnded(getLocalName());
    }

    public record DoneReport(String role, Map<String, Object> statistics) {}

    private String typeOf(AID sender) {
        for (Map.Entry<String, AID> e : peers.entrySet()) {
            if (e.getValue().equals(sender)) return e.getKey();
        }
        return sender.getLocalName();
    }

    @Override
    protected void takeDown() {
        try {
            DFService.deregister(this);
        } catch (FIPAException | RuntimeException ignored) {
            // The platform may already be going down; nothing to undo then.
        }
        if (worker != null) worker.shutdownNow();
    }

    private final class Dispatcher extends CyclicBehaviour {
        private final MessageTemplate ours = new MessageTemplate(new MessageTemplate.MatchExpression() {
            @Override
            public boolean match(ACLMessage msg) {
                return msg.getOntology() != null && msg.getOntology().startsWith(Protocol.PREFIX);
            }
        });

        @Override
        public void action() {
            ACLMessage m = myAgent.receive(ours);
            if (m == null) {
                block();
                return;
            }
            if (!peersReady) {
                deferred.addLast(m);
                return;
            }
            dispatch(m);
        }
    }

    private void dispatch(ACLMessage m) {
        try {
            switch (m.getPerformative()) {
                case ACLMessage.SUBSCRIBE -> onSubscribe(m);
                case ACLMessage.CANCEL -> onCancel(m);
                default -> {
                    Consumer<ACLMessage> h = handlers.get(m.getOntology());
                    if (h != null) {
                        h.accept(m);
                    } else if (m.getPerformative() == ACLMessage.REQUEST || m.getPerformative() == ACLMessage.QUERY_REF) {
                        ACLMessage r = reply(m, ACLMessage.NOT_UNDERSTOOD);
                        r.setContent("\"" + getLocalName() + " does not handle " + m.getOntology() + "\"");
                        deliver(r);
                    }
                }
            }
        } catch (RuntimeException e) {
            fail(e);
        }
    }

    /**
     * The AMS answers FAILURE to a message for an agent that is gone (a visitor agent that departed a
     * moment before its last path point arrived). Nothing is to be done then; without this they pile up.
     */
    private final class UndeliverableSweeper extends CyclicBehaviour {
        private MessageTemplate template;

        @Override
        public void action() {
            if (template == null) {
                template = MessageTemplate.and(MessageTemplate.MatchPerformative(ACLMessage.FAILURE),
                        MessageTemplate.MatchSender(myAgent.getAMS()));
            }
            if (myAgent.receive(template) == null) block();
        }
    }

    private final class O2ADrain extends CyclicBehaviour {
        @Override
        public void action() {
            Object o = myAgent.getO2AObject();
            if (o == null) {
                block();
                return;
            }
            try {
                if (o instanceof Completion<?> c) {
                    c.run(VtAgent.this);
                } else {
                    onO2A(o);
                }
            } catch (RuntimeException e) {
                fail(e);
            }
        }
    }
}

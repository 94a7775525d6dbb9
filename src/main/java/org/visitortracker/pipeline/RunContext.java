package org.visitortracker.pipeline;

import org.visitortracker.store.VisitorStore;

import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.CompletableFuture;
import java.util.function.Consumer;

/**
 * What the launcher hands to the agents it starts in its own JVM: the factory of core objects, the
 * store, where to write results, and where to report progress, completion and failure. Agents never
 * share mutable state through it; each builds its own core objects from the factory.
 */
public final class RunContext {
    private final PipelineFactory factory;
    private final VisitorStore store;
    private final Path resultsFile;
    private final Consumer<Progress> progress;
    private final CompletableFuture<Map<String, Map<String, Object>>> done = new CompletableFuture<>();

    private final java.util.concurrent.ConcurrentHashMap<String, java.util.concurrent.atomic.LongAdder> sent = new java.util.concurrent.ConcurrentHashMap<>();

    public void countSent(String ontology) {
        sent.computeIfAbsent(ontology, k -> new java.util.concurrent.atomic.LongAdder()).increment();
    }

    /** Messages sent so far, by ontology. */
    public Map<String, Long> messagesSent() {
        Map<String, Long> m = new TreeMap<>();
        sent.forEach((k, v) -> m.put(k, v.sum()));
        return m;
    }

    public record Progress(int frame, int present, int visitorsTotal) {}

    public RunContext(PipelineFactory factory, VisitorStore store, Path resultsFile, Consumer<Progress> progress) {
        this.factory = factory;
        this.store = store;
        this.resultsFile = resultsFile;
        this.progress = progress == null ? p -> {} : progress;
    }

    public PipelineFactory factory() { return factory; }

    /** May be null (benchmark runs that keep nothing). */
    public VisitorStore store() { return store; }

    public Path resultsFile() { return resultsFile; }

    public void progress(Progress p) { progress.accept(p); }

    /** Statistics of every role, keyed by DF service type, once the control agent saw every role end. */
    public CompletableFuture<Map<String, Map<String, Object>>> done() { return done; }

    private final java.util.Set<String> awaitedLocal = java.util.concurrent.ConcurrentHashMap.newKeySet();

    /**
     * For a container that joins a platform (no control agent here): complete once these locally hosted
     * agents (by local name) have all ended.
     */
    public void completeWhenEnded(java.util.Collection<String> localAgents) {
        awaitedLocal.addAll(localAgents);
    }

    /** An agent of this JVM has ended its part of the dataflow. */
    public void agentEnded(String localName) {
        if (awaitedLocal.remove(localName) && awaitedLocal.isEmpty()) done.complete(Map.of());
    }

    public void complete(Map<String, Map<String, Object>> statistics) {
        done.complete(new TreeMap<>(statistics));
    }

    public void fail(String who, Throwable t) {
        done.completeExceptionally(new RunFailure(who + ": " + (t.getMessage() == null ? t.toString() : t.getMessage()), t));
    }

    public static final class RunFailure extends RuntimeException {
        public RunFailure(String message, Throwable cause) {
            super(message, cause);
        }
    }
}

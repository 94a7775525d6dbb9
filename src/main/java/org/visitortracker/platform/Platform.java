package org.visitortracker.platform;

import jade.core.Profile;
import jade.core.ProfileImpl;
import jade.core.Runtime;
import jade.wrapper.AgentContainer;
import jade.wrapper.AgentController;
import jade.wrapper.StaleProxyException;
import org.visitortracker.agents.BehaviourPredictionAgent;
import org.visitortracker.agents.ControlAgent;
import org.visitortracker.agents.CountAgent;
import org.visitortracker.agents.DepthAgent;
import org.visitortracker.agents.DirectionAgent;
import org.visitortracker.agents.HistogramAgent;
import org.visitortracker.agents.MotionDetectionAgent;
import org.visitortracker.agents.PositionAgent;
import org.visitortracker.agents.SearchAgent;
import org.visitortracker.agents.SpeedAgent;
import org.visitortracker.agents.TrackingAgent;
import org.visitortracker.pipeline.RunContext;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * A JADE main container in this JVM and the tracker's agents in it. JADE is our distributed engine:
 * the same agents can live in other containers on other hosts (docs/distributed.md); nothing here
 * replaces it.
 */
public final class Platform implements AutoCloseable {
    /** Agent names and classes, in start order: sinks before sources, so no message waits for its receiver. */
    public static final Map<String, Class<?>> AGENTS = new LinkedHashMap<>();

    static {
        AGENTS.put("tracking", TrackingAgent.class);
        AGENTS.put("count", CountAgent.class);
        AGENTS.put("prediction", BehaviourPredictionAgent.class);
        AGENTS.put("speed", SpeedAgent.class);
        AGENTS.put("direction", DirectionAgent.class);
        AGENTS.put("depth", DepthAgent.class);
        AGENTS.put("position", PositionAgent.class);
        AGENTS.put("search", SearchAgent.class);
        AGENTS.put("histogram", HistogramAgent.class);
        AGENTS.put("control", ControlAgent.class);
        AGENTS.put("motion", MotionDetectionAgent.class);
    }

    private final AgentContainer container;
    private final boolean main;

    private Platform(AgentContainer container, boolean main) {
        this.container = container;
        this.main = main;
    }

    /**
     * JADE's loggers: its classes log under "jade", its system agents under their own names (the AMS's
     * exit hook warns "JVM is terminating" as "ams"). Held strongly, because java.util.logging keeps loggers
     * only weakly and a collected logger loses its level.
     */
    private static final List<Logger> JADE_LOGGERS = List.of(Logger.getLogger("jade"), Logger.getLogger("ams"), Logger.getLogger("df"));

    private static boolean isJade(String logger) {
        return logger != null && (logger.startsWith("jade") || logger.equals("ams") || logger.equals("df"));
    }

    /** JADE's java.util.logging floods the terminal at INFO; keep it to warnings unless asked. */
    public static void quietLogging(boolean verbose) {
        Level level = verbose ? Level.INFO : Level.WARNING;
        Logger root = Logger.getLogger("");
        root.setLevel(level);
        for (var h : root.getHandlers()) {
            h.setLevel(level);
            // The JVM's logging hook resets every level at exit, racing JADE's exit hook; a handler's filter stays.
            h.setFilter(verbose ? null : r -> !isJade(r.getLoggerName()) || r.getLevel().intValue() >= Level.SEVERE.intValue());
        }
        for (Logger l : JADE_LOGGERS) l.setLevel(verbose ? Level.INFO : Level.SEVERE);
    }

    /** A container's profile: the main container's address, our own listening address, loopback-only if asked. */
    private static ProfileImpl profile(PlatformConfig cfg, String mainHost, int mainPort, boolean main) {
        ProfileImpl p = new ProfileImpl(mainHost, mainPort, cfg.platformName(), main);
        p.setParameter(Profile.LOCAL_HOST, cfg.host());
        p.setParameter(Profile.LOCAL_PORT, Integer.toString(cfg.port()));
        if (cfg.loopbackOnly()) {
            // -local-host alone still listens on every interface.
            p.setParameter("jade_imtp_leap_JICP_JICPServer_acceptlocalhostonly", "true");
            p.setParameter("detect-main", "false");
        }
        p.setParameter(Profile.FILE_DIR, System.getProperty("java.io.tmpdir") + "/");
        return p;
    }

    public static Platform start(PlatformConfig cfg) {
        Runtime rt = Runtime.instance();
        rt.setCloseVM(false);
        ProfileImpl p = profile(cfg, cfg.host(), cfg.port(), true);
        if (!cfg.httpMtp()) p.setParameter("nomtp", "true");
        AgentContainer c = rt.createMainContainer(p);
        if (c == null) {
            throw new IllegalStateException("JADE main container did not start on " + cfg.host() + ":" + cfg.port()
                    + " (port in use? set platform.port)");
        }
        return new Platform(c, true);
    }

    public AgentContainer container() {
        return container;
    }

    /**
     * A peripheral container in this JVM joining the main container at {@code mainHost:mainPort}: how agents
     * spread over hosts (JADE's own IMTP carries their messages; we write no transport of our own).
     */
    public static Platform join(PlatformConfig cfg, String mainHost, int mainPort) {
        Runtime rt = Runtime.instance();
        rt.setCloseVM(false);
        AgentContainer c = rt.createAgentContainer(profile(cfg, mainHost, mainPort, false));
        if (c == null) {
            throw new IllegalStateException("cannot join the JADE main container at " + mainHost + ":" + mainPort);
        }
        return new Platform(c, false);
    }

    /** Starts every role agent with the run context. */
    public List<AgentController> startTracker(RunContext ctx) {
        return startTracker(ctx, AGENTS.keySet());
    }

    /** Starts the named role agents (a subset, when the others live in another container). */
    public List<AgentController> startTracker(RunContext ctx, java.util.Collection<String> names) {
        List<AgentController> started = new ArrayList<>();
        for (String n : names) {
            if (!AGENTS.containsKey(n)) throw new IllegalArgumentException("no agent role '" + n + "'; roles: " + AGENTS.keySet());
        }
        try {
            for (Map.Entry<String, Class<?>> e : AGENTS.entrySet()) {
                if (!names.contains(e.getKey())) continue;
                AgentController a = container.createNewAgent(e.getKey(), e.getValue().getName(), new Object[] {ctx});
                a.start();
                started.add(a);
            }
        } catch (StaleProxyException e) {
            throw new IllegalStateException("cannot start agents: " + e.getMessage(), e);
        }
        return started;
    }

    /** JADE's RMA and a Sniffer already watching the tracker's agents and every visitor agent. */
    public void startGui() {
        try {
            container.createNewAgent("rma", "jade.tools.rma.rma", new Object[0]).start();
            // The Sniffer reads its arguments as one "preload" description: agents separated by ';' (words after
            // a name would be taken as performatives to show). Given in code, the ';' needs no escaping from
            // JADE's command-line parser, which is what cannot carry it in -agents.
            String preload = String.join(";", AGENTS.keySet()) + ";visitor-*";
            container.createNewAgent("sniffer", "jade.tools.sniffer.Sniffer", new Object[] {preload}).start();
        } catch (StaleProxyException e) {
            throw new IllegalStateException("cannot start the JADE GUI: " + e.getMessage(), e);
        }
    }

    /**
     * Stops this container; for a main container, the whole platform. Killing only the main container left
     * its AMS and DF threads alive (non-daemon) in the JVM, one pair per platform, until a later start hung;
     * the platform controller's kill ends them too (measured: none left after three platforms).
     */
    @Override
    public void close() {
        try {
            if (main) container.getPlatformController().kill();
            else container.kill();
        } catch (StaleProxyException ignored) {
            // already gone
        } catch (jade.wrapper.ControllerException e) {
            try {
                container.kill();
            } catch (StaleProxyException ignored) {
                // already gone
            }
        }
    }
}

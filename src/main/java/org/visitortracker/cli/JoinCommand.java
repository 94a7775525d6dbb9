package org.visitortracker.cli;

import org.visitortracker.config.Settings;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.platform.Platform;
import org.visitortracker.platform.PlatformConfig;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

import java.util.List;
import java.util.concurrent.Callable;

/**
 * {@code visitor-tracker join}: a JADE container on this host joining a main container elsewhere, hosting
 * some of the tracker's roles (for instance the motion-detection agent next to its camera, or the
 * kinematics agents on a spare machine). Its agents build their core objects from this host's
 * configuration, which must describe the same run. The control agent (it completes the run) and the
 * roles that write the H2 store (histogram, count, tracking, prediction) stay with the main container,
 * whose JVM owns the store.
 */
@Command(name = "join", mixinStandardHelpOptions = true,
        description = "Host some of the tracker's agents in a container joining a main container on another host.")
public final class JoinCommand implements Callable<Integer> {
    /** The control agent completes the run and the store's writers share the main JVM's H2: those stay home. */
    static final List<String> REMOTE_ROLES = List.of("motion", "search", "position", "speed", "direction", "depth");

    @Option(names = "--main-host", required = true, description = "Host of the main container.")
    String mainHost;

    @Option(names = "--main-port", defaultValue = "1099", description = "Port of the main container (default 1099).")
    int mainPort;

    @Option(names = "--agents", required = true, split = ",", description = "Roles to host here, of " + "motion, search, position, speed, direction, depth.")
    List<String> agents;

    @Mixin
    RunOptions what = new RunOptions();

    @Override
    public Integer call() throws Exception {
        Platform.quietLogging(false);
        ConfiguredPipeline pipeline;
        PlatformConfig cfg;
        try {
            for (String a : agents) {
                if (!REMOTE_ROLES.contains(a)) {
                    throw new IllegalArgumentException("--agents: '" + a + "' cannot leave the main container; allowed " + REMOTE_ROLES);
                }
            }
            Settings s = what.settings();
            pipeline = what.pipeline(s);
            cfg = PlatformConfig.from(s);
            RunOptions.rejectUnknownKeys(s);
        } catch (IllegalArgumentException e) {
            System.err.println("visitor-tracker: " + e.getMessage());
            return 2;
        }
        RunContext ctx = new RunContext(pipeline, null, null, null);
        ctx.completeWhenEnded(agents);
        Platform p = Platform.join(cfg, mainHost, mainPort);
        p.startTracker(ctx, agents);
        System.err.println("visitor-tracker: hosting " + agents + " for the platform at " + mainHost + ":" + mainPort + " (Ctrl-C to leave)");
        try {
            ctx.done().get();
            return 0;
        } catch (java.util.concurrent.ExecutionException e) {
            System.err.println("visitor-tracker: " + e.getCause().getMessage());
            return 1;
        } finally {
            p.close();
        }
    }
}

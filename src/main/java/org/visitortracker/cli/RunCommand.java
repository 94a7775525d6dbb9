package org.visitortracker.cli;

import com.fasterxml.jackson.databind.SerializationFeature;
import org.visitortracker.agents.AclCodec;
import org.visitortracker.config.Settings;
import org.visitortracker.mot.MotFormatException;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.pipeline.SingleThreadRunner;
import org.visitortracker.platform.Platform;
import org.visitortracker.platform.PlatformConfig;
import org.visitortracker.store.VisitorStore;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutionException;

/** {@code visitor-tracker run}: the tracker's agents on a video, an image folder, a camera or a det.txt. */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = "Track the visitors of a video, image folder or camera with the JADE agents.")
public final class RunCommand implements java.util.concurrent.Callable<Integer> {
    static final String DEMO_VIDEO = RunOptions.DEMO_VIDEO;

    @Mixin
    RunOptions what = new RunOptions();

    @Option(names = "--out", paramLabel = "DIR", description = "Output folder. Default: out/<name>/.")
    Path out;

    @Option(names = "--gui", description = "Open JADE's RMA and the Sniffer watching the tracker's agents.")
    boolean gui;

    @Option(names = "--keep-open", description = "With --gui: keep the platform and its windows open after the run until Ctrl-C.")
    boolean keepOpen;

    @Option(names = "--no-agents", description = "Run the same core in one thread, without agents (the paper's 'without MAS').")
    boolean noAgents;

    @Option(names = "--agents", split = ",", paramLabel = "ROLE,...",
            description = "Roles to host in this JVM (default all); the others join from other hosts with 'visitor-tracker join'.")
    java.util.List<String> agents;

    @Option(names = "--verbose", description = "Let JADE and OpenCV log at INFO.")
    boolean verbose;

    @Override
    public Integer call() {
        Platform.quietLogging(verbose);
        PrintStream err = System.err;
        ConfiguredPipeline pipeline;
        PlatformConfig platformCfg;
        Path outDir;
        Settings settings;
        try {
            settings = what.settings();
            pipeline = what.pipeline(settings);
            platformCfg = PlatformConfig.from(settings);
            RunOptions.rejectUnknownKeys(settings);
            outDir = out != null ? out : Path.of("out", pipeline.sequenceName());
            Files.createDirectories(outDir);
        } catch (IllegalArgumentException | MotFormatException | UncheckedIOException | IOException e) {
            err.println("visitor-tracker: " + e.getMessage());
            return 2;
        }

        Path results = outDir.resolve(pipeline.sequenceName() + ".txt");
        Progress progress = new Progress(err, pipeline.maxFrames());
        String mode = noAgents ? "single-thread" : "agents";
        long t0 = System.nanoTime();
        Map<String, Map<String, Object>> roles = Map.of();
        String status = "finished", message = null;
        int code = 0;
        try (VisitorStore store = VisitorStore.open(outDir, String.valueOf(what.effectiveSource() == null ? what.detections : what.effectiveSource()),
                pipeline.sequenceName(), pipeline.describe())) {
            RunContext ctx = new RunContext(pipeline, store, results, progress::update);
            try {
                if (noAgents) {
                    roles = SingleThreadRunner.run(ctx);
                } else {
                    roles = runAgents(ctx, platformCfg);
                }
            } catch (RuntimeException | ExecutionException e) {
                Throwable c = e instanceof ExecutionException && e.getCause() != null ? e.getCause() : e;
                status = "failed";
                message = c.getMessage() == null ? c.toString() : c.getMessage();
                code = 1;
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                status = "failed";
                message = "interrupted";
                code = 1;
            }
            progress.finish();
            double seconds = (System.nanoTime() - t0) / 1e9;
            Map<String, Object> summary = RunSummary.of(status, mode, pipeline.sequenceName(), seconds, roles, message);
            if (!noAgents) summary.put("messages", ctx.messagesSent());
            store.finishRun(code == 0, RunSummary.intOf(roles, "vt-motion-detection", "frames"), message);
            writeJson(outDir.resolve("summary.json"), summary);
            if (code == 0) {
                int merged = (Integer) summary.get("visitors_merged");
                err.printf(Locale.ROOT, "%s: %d frames in %.1f s (%.1f fps, %s), %d visitors registered%s, at most %d present, %d speed alarms; results %s%n",
                        pipeline.sequenceName(), summary.get("frames"), seconds, summary.get("fps"), mode,
                        summary.get("visitors_total"), merged > 0 ? " (" + merged + " more ids merged into them)" : "",
                        summary.get("visitors_present_max"), summary.get("speed_alarms"), results);
            } else {
                err.println("visitor-tracker: run failed: " + message);
            }
        } catch (IllegalStateException e) {
            err.println("visitor-tracker: " + e.getMessage());
            return 1;
        }
        return code;
    }

    private Map<String, Map<String, Object>> runAgents(RunContext ctx, PlatformConfig cfg) throws ExecutionException, InterruptedException {
        Platform platform = Platform.start(cfg);
        try {
            if (gui) platform.startGui();
            if (agents == null) {
                platform.startTracker(ctx);
            } else {
                for (String home : java.util.List.of("control", "histogram", "count", "tracking", "prediction")) {
                    if (!agents.contains(home)) throw new IllegalArgumentException("--agents must include " + home + " (it stays with the main container)");
                }
                platform.startTracker(ctx, agents);
                System.err.println("visitor-tracker: waiting for the other roles to join " + cfg.host() + ":" + cfg.port());
            }
            Map<String, Map<String, Object>> roles = ctx.done().get();
            if (gui && keepOpen) {
                System.err.println("visitor-tracker: run finished; the platform stays open (Ctrl-C to quit)");
                Thread.currentThread().join();
            }
            return roles;
        } finally {
            platform.close();
        }
    }

    static void writeJson(Path file, Object value) {
        try {
            AclCodec.JSON.writer().with(SerializationFeature.INDENT_OUTPUT).writeValue(file.toFile(), value);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file + ": " + e.getMessage(), e);
        }
    }

    /** The progress line: frame, fps, visitors present; redrawn in place on a terminal, a line every 100 frames otherwise. */
    static final class Progress {
        private final PrintStream out;
        private final int total;
        private final boolean terminal = System.console() != null;
        private final long start = System.nanoTime();
        private long lastDraw;
        private boolean drawn;

        Progress(PrintStream out, int total) {
            this.out = out;
            this.total = total;
        }

        synchronized void update(RunContext.Progress p) {
            long now = System.nanoTime();
            boolean due = terminal ? now - lastDraw > 250_000_000L : p.frame() % 100 == 0;
            if (!due) return;
            lastDraw = now;
            double fps = p.frame() / Math.max(1e-9, (now - start) / 1e9);
            String line = String.format(Locale.ROOT, "frame %d%s  %.1f fps  %d present  %d registered",
                    p.frame(), total > 0 ? "/" + total : "", fps, p.present(), p.visitorsTotal());
            if (terminal) {
                out.print("\r" + line + "   ");
                drawn = true;
            } else {
                out.println(line);
            }
        }

        synchronized void finish() {
            if (drawn) out.println();
        }
    }
}

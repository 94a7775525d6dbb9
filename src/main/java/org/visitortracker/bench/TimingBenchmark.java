package org.visitortracker.bench;

import me.tongfei.progressbar.ProgressBar;
import org.visitortracker.config.Settings;
import org.visitortracker.cv.OpenCv;
import org.visitortracker.metrics.MotMetrics;
import org.visitortracker.metrics.MotScorer;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.pipeline.RunSpec;
import org.visitortracker.pipeline.SingleThreadRunner;
import org.visitortracker.platform.Platform;
import org.visitortracker.platform.PlatformConfig;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.ZoneOffset;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * The paper's running-time experiment "with and without agents for 10–700 objects": synthetic scenes of N
 * objects ({@link SyntheticScene}, det-only input, fixed seed) run (a) by {@link SingleThreadRunner} and
 * (b) by the JADE agents ({@link Platform}), with visitor agents on (one agent per visitor, capped by
 * {@code analysis.visitor-agents-max}) and off. Wall time per frame is measured from the first frame to the
 * results file, excluding the JVM's and the platform's start (reported apart). Writes {@code timing.md},
 * {@code timing.json}, {@code timing.png}.
 *
 * <p>Options (system properties): {@code bench.timing.objects} (default 10,50,100,200,400,700),
 * {@code bench.timing.frames} (100), {@code bench.timing.seed} (42), {@code bench.timing.port} (1199),
 * {@code bench.out} (target/benchmark), {@code bench.config} (agents.properties when present).
 */
public final class TimingBenchmark {
    public static final String SINGLE = "single-thread", AGENTS = "agents", AGENTS_NO_VISITOR = "agents, no visitor agents";
    static final List<String> MODES = List.of(SINGLE, AGENTS, AGENTS_NO_VISITOR);

    /** One measured run. {@code error} non-null when it failed. */
    public record Measurement(int objects, String mode, int frames, double seconds, double platformStartSeconds,
                              int visitorAgents, Boolean sameAsSingleThread, Double mota, Double idf1, String error,
                              List<String> failedAttempts) {
        public Measurement {
            failedAttempts = List.copyOf(failedAttempts);
        }

        Measurement withFailedAttempts(List<String> f) {
            return new Measurement(objects, mode, frames, seconds, platformStartSeconds, visitorAgents, sameAsSingleThread,
                    mota, idf1, error, f);
        }

        public double msPerFrame() {
            return error == null && frames > 0 ? 1000 * seconds / frames : Double.NaN;
        }
    }

    public record Options(List<Integer> objects, int frames, long seed, int port, Path out, Path config, List<String> modes) {
        public static Options fromSystem() {
            List<Integer> n = new ArrayList<>();
            for (String s : MotBenchmark.list(MotBenchmark.prop("bench.timing.objects", "10,50,100,200,400,700"))) {
                int v = Integer.parseInt(s);
                if (v < 1) throw new IllegalArgumentException("bench.timing.objects: " + v + " must be >= 1");
                n.add(v);
            }
            int frames = Integer.parseInt(MotBenchmark.prop("bench.timing.frames", "100"));
            if (frames < 2) throw new IllegalArgumentException("bench.timing.frames must be >= 2");
            String cfg = MotBenchmark.prop("bench.config", "");
            Path config = !cfg.isEmpty() ? Path.of(cfg) : Files.isRegularFile(Path.of("agents.properties")) ? Path.of("agents.properties") : null;
            List<String> modes = new ArrayList<>();
            for (String m : MotBenchmark.prop("bench.timing.modes", String.join(";", MODES)).split(";")) {
                if (!MODES.contains(m.strip())) throw new IllegalArgumentException("bench.timing.modes: '" + m + "' is not one of " + MODES + " (separate with ;)");
                modes.add(m.strip());
            }
            return new Options(n, frames, Long.parseLong(MotBenchmark.prop("bench.timing.seed", "42")),
                    Integer.parseInt(MotBenchmark.prop("bench.timing.port", "1199")),
                    Path.of(MotBenchmark.prop("bench.out", "target/benchmark")), config, modes);
        }
    }

    private final Options options;
    private final Settings base;
    private ProgressBar bar;

    TimingBenchmark(Options options, Settings base) {
        this.options = options;
        this.base = base;
    }

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        int code;
        try {
            Options o = Options.fromSystem();
            OpenCv.load();
            Platform.quietLogging(false);
            code = new TimingBenchmark(o, o.config() == null ? Settings.empty() : Settings.load(o.config())).run();
        } catch (IllegalArgumentException | UncheckedIOException e) {
            System.err.println("timing benchmark: " + e.getMessage());
            code = 2;
        }
        System.exit(code);
    }

    int run() {
        Path dir = options.out().resolve("timing");
        long total = 0;
        for (int ignored : options.objects()) total += (long) options.frames() * options.modes().size();
        System.err.printf(Locale.ROOT, "timing benchmark: objects %s, %d frames each, modes %s; output %s%n",
                options.objects(), options.frames(), options.modes(), options.out());
        List<Measurement> all = new ArrayList<>();
        try (ProgressBar pb = Progress.bar("timing", total + 20L * options.modes().size())) {
            bar = pb;
            // Warm-up, not measured: class loading and JIT would otherwise be charged to the first mode.
            SyntheticScene warm = SyntheticScene.generate(options.objects().get(0), 20, options.seed());
            Path warmDir = dir.resolve("warm-up");
            warm.write(warmDir);
            for (String mode : options.modes()) measure(warm, warmDir, mode, warmDir.resolve(slug(mode) + ".txt"), null);

            for (int n : options.objects()) {
                SyntheticScene scene = SyntheticScene.generate(n, options.frames(), options.seed());
                Path sceneDir = dir.resolve("scenes").resolve(scene.name());
                scene.write(sceneDir);
                Path single = null;
                for (String mode : options.modes()) {
                    Path results = dir.resolve("results").resolve(slug(mode)).resolve(scene.name() + ".txt");
                    pb.setExtraMessage(n + " objects, " + mode);
                    Measurement m = measure(scene, sceneDir, mode, results, single);
                    if (mode.equals(SINGLE) && m.error() == null) single = results;
                    all.add(m);
                }
            }
        } finally {
            bar = null;
        }
        String generated = ZonedDateTime.now(ZoneOffset.UTC).format(DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm 'UTC'"));
        write(options, generated, ReportWriter.machine(), all, options.out());
        for (Measurement m : all) {
            System.err.printf(Locale.ROOT, "%4d objects  %-26s %9.2f ms/frame%s%n", m.objects(), m.mode(), m.msPerFrame(),
                    m.error() == null ? "" : "  FAILED: " + m.error());
        }
        System.err.println("timing benchmark: " + options.out().resolve("timing.md"));
        return all.stream().anyMatch(m -> m.error() != null) ? 1 : 0;
    }

    static String slug(String mode) {
        return mode.replace(", ", "-").replace(' ', '-');
    }

    /**
     * Measures one mode on one scene. A failed agent run is tried again (at most {@value #ATTEMPTS} times) and
     * every failure is kept for the report: the agents' start has a race (see docs/benchmark.md) that a
     * benchmark must not hide.
     */
    private Measurement measure(SyntheticScene scene, Path sceneDir, String mode, Path results, Path singleResults) {
        List<String> failures = new ArrayList<>();
        long start = bar.getCurrent();
        for (int attempt = 1; ; attempt++) {
            bar.stepTo(start);
            Measurement m = measureOnce(scene, sceneDir, mode, results, singleResults);
            if (m.error() == null || attempt >= ATTEMPTS || mode.equals(SINGLE)) {
                return m.withFailedAttempts(failures);
            }
            failures.add(m.error());
        }
    }

    static final int ATTEMPTS = 3;

    private Measurement measureOnce(SyntheticScene scene, Path sceneDir, String mode, Path results, Path singleResults) {
        long start = bar.getCurrent();
        try {
            Files.createDirectories(results.getParent());
            Settings s = base.with("analysis.visitor-agents", Boolean.toString(!mode.equals(AGENTS_NO_VISITOR)));
            RunSpec spec = new RunSpec(null, sceneDir.resolve("det").resolve("det.txt"), sceneDir.resolve("seqinfo.ini"), scene.name(), 0);
            ConfiguredPipeline pipeline = new ConfiguredPipeline(spec, s); // reads det.txt: outside the measured time
            RunContext ctx = new RunContext(pipeline, null, results, p -> bar.stepTo(start + Math.min(p.frame(), scene.frames())));
            double seconds, platformStart = Double.NaN;
            Map<String, Map<String, Object>> stats;
            if (mode.equals(SINGLE)) {
                long t0 = System.nanoTime();
                stats = SingleThreadRunner.run(ctx);
                seconds = (System.nanoTime() - t0) / 1e9;
            } else {
                long p0 = System.nanoTime();
                Platform platform = Platform.start(PlatformConfig.from(s).withPort(options.port()));
                try {
                    long t0 = System.nanoTime();
                    platformStart = (t0 - p0) / 1e9;
                    platform.startTracker(ctx);
                    stats = ctx.done().get(60, TimeUnit.MINUTES);
                    seconds = (System.nanoTime() - t0) / 1e9;
                } finally {
                    platform.close();
                }
            }
            bar.stepTo(start + scene.frames());
            int frames = intStat(stats, "vt-motion-detection", "frames");
            int visitorAgents = intStat(stats, "vt-control", "visitor_agents_created");
            Boolean same = singleResults == null ? null : Files.mismatch(singleResults, results) == -1;
            MotMetrics m = new MotScorer().scoreFiles(sceneDir.resolve("gt").resolve("gt.txt"), results);
            return new Measurement(scene.objects(), mode, frames, seconds, platformStart, visitorAgents, same, m.mota(), m.idf1(), null, List.of());
        } catch (java.util.concurrent.ExecutionException e) {
            return failed(scene, mode, start, e.getCause() == null ? e : e.getCause());
        } catch (TimeoutException e) {
            return failed(scene, mode, start, new IllegalStateException("no result after 60 min"));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return failed(scene, mode, start, e);
        } catch (RuntimeException | IOException e) {
            return failed(scene, mode, start, e);
        }
    }

    private Measurement failed(SyntheticScene scene, String mode, long start, Throwable e) {
        bar.stepTo(start + scene.frames());
        String msg = e.getMessage() == null ? e.toString() : e.getMessage();
        System.err.println("\ntiming benchmark: " + scene.objects() + " objects, " + mode + " failed (" + msg + ")");
        return new Measurement(scene.objects(), mode, 0, Double.NaN, Double.NaN, 0, null, null, null, msg, List.of());
    }

    private static int intStat(Map<String, Map<String, Object>> stats, String role, String key) {
        Map<String, Object> r = stats.get(role);
        Object v = r == null ? null : r.get(key);
        return v instanceof Number n ? n.intValue() : 0;
    }

    /** timing.md, timing.json and timing.png in {@code out}. */
    static void write(Options o, String generated, Map<String, Object> machine, List<Measurement> all, Path out) {
        try {
            Files.createDirectories(out);
            Files.writeString(out.resolve("timing.md"), markdown(o, generated, machine, all), StandardCharsets.UTF_8);
            Map<String, Object> j = new LinkedHashMap<>();
            j.put("generated", generated);
            j.put("machine", machine);
            Map<String, Object> opts = new LinkedHashMap<>();
            opts.put("objects", o.objects());
            opts.put("frames", o.frames());
            opts.put("seed", o.seed());
            opts.put("frame_rate", SyntheticScene.FRAME_RATE);
            opts.put("noise_px", SyntheticScene.NOISE_PX);
            opts.put("area_per_object_px2", SyntheticScene.AREA_PER_OBJECT);
            j.put("options", opts);
            List<Map<String, Object>> rows = new ArrayList<>();
            for (Measurement m : all) {
                Map<String, Object> r = new LinkedHashMap<>();
                r.put("objects", m.objects());
                r.put("mode", m.mode());
                r.put("frames", m.frames());
                r.put("seconds", finite(m.seconds()));
                r.put("ms_per_frame", finite(m.msPerFrame()));
                r.put("platform_start_seconds", finite(m.platformStartSeconds()));
                r.put("visitor_agents", m.visitorAgents());
                r.put("same_results_as_single_thread", m.sameAsSingleThread());
                r.put("mota", m.mota());
                r.put("idf1", m.idf1());
                if (m.error() != null) r.put("error", m.error());
                r.put("failed_attempts", m.failedAttempts());
                rows.add(r);
            }
            j.put("measurements", rows);
            ReportWriter.JSON.writeValue(out.resolve("timing.json").toFile(), j);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write timing results in " + out + ": " + e.getMessage(), e);
        }
        Map<String, TreeMap<Integer, Double>> series = new LinkedHashMap<>();
        for (Measurement m : all) {
            if (m.error() == null) series.computeIfAbsent(m.mode(), k -> new TreeMap<>()).put(m.objects(), m.msPerFrame());
        }
        Charts.timing(series, out.resolve("timing.png"));
    }

    static String markdown(Options o, String generated, Map<String, Object> machine, List<Measurement> all) {
        StringBuilder md = new StringBuilder("# Running time with and without agents\n\n");
        md.append("Generated ").append(generated).append(" on ").append(ReportWriter.machineLine(machine)).append(".\n\n");
        md.append(String.format(Locale.ROOT, "Synthetic scenes (`SyntheticScene`, seed %d): N boxes at constant velocity, bouncing off "
                + "the border, detection noise σ = %.1f px, %d frames at %.0f fps, det.txt input (no pixels). Wall time per frame "
                + "from the first frame to the results file; the JADE platform's start is excluded and shown apart. "
                + "Visitor agents: one JADE agent per visitor, at most `analysis.visitor-agents-max`. "
                + "Same = results file byte-identical to the single-thread run's. MOTA/IDF1 against the scene's own ground truth "
                + "(a sanity check that the tracker tracked, not a benchmark figure).\n\n",
                o.seed(), SyntheticScene.NOISE_PX, o.frames(), SyntheticScene.FRAME_RATE));
        md.append("| objects | mode | ms/frame | × single-thread | platform start s | visitor agents | same | MOTA | IDF1 |\n");
        md.append("|---:|---|---:|---:|---:|---:|---|---:|---:|\n");
        Map<Integer, Double> single = new TreeMap<>();
        for (Measurement m : all) if (m.mode().equals(SINGLE) && m.error() == null) single.put(m.objects(), m.msPerFrame());
        for (Measurement m : all) {
            if (m.error() != null) {
                md.append("| ").append(m.objects()).append(" | ").append(m.mode()).append(" | failed: ")
                        .append(m.error().replace('|', '/')).append(" | | | | | | |\n");
                continue;
            }
            Double s = single.get(m.objects());
            md.append("| ").append(m.objects()).append(" | ").append(m.mode()).append(" | ")
                    .append(String.format(Locale.ROOT, "%.2f", m.msPerFrame())).append(" | ")
                    .append(s == null || m.mode().equals(SINGLE) ? "1" : String.format(Locale.ROOT, "%.2f", m.msPerFrame() / s)).append(" | ")
                    .append(Double.isFinite(m.platformStartSeconds()) ? String.format(Locale.ROOT, "%.2f", m.platformStartSeconds()) : "–")
                    .append(" | ").append(m.visitorAgents()).append(" | ")
                    .append(m.sameAsSingleThread() == null ? "–" : m.sameAsSingleThread() ? "yes" : "**no**").append(" | ")
                    .append(ReportWriter.pct(m.mota() == null ? Double.NaN : m.mota())).append(" | ")
                    .append(ReportWriter.pct(m.idf1() == null ? Double.NaN : m.idf1())).append(" |\n");
        }
        long retried = all.stream().filter(m -> !m.failedAttempts().isEmpty()).count();
        if (retried > 0) {
            md.append("\nAgent runs that failed and were started again (the agents' start-up race): ");
            List<String> l = new ArrayList<>();
            for (Measurement m : all) {
                if (!m.failedAttempts().isEmpty()) l.add(m.objects() + " objects, " + m.mode() + ": " + m.failedAttempts().size()
                        + " × \"" + m.failedAttempts().get(0) + "\"");
            }
            md.append(String.join("; ", l)).append(".\n");
        }
        md.append("\nPlot: `timing.png` (log-log). Measured on a shared machine: other jobs may add noise; one run per point.\n");
        return md.toString();
    }

    private static Double finite(double x) {
        return Double.isFinite(x) ? x : null;
    }
}

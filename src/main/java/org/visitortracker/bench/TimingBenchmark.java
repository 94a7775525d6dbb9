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
import java.util.concurrent.atomic.AtomicLong;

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

    /**
     * One measured run (the median of its repeats). {@code seconds}: from the start of the run (agents: from
     * {@code startTracker}) to the results file; {@code firstFrameSeconds}: to the first frame's tracks, which for
     * the agents includes starting them and their directory look-ups. {@code error} non-null when it failed;
     * {@code failedAttempts} the failures that were started again.
     */
    public record Measurement(int objects, String mode, int frames, double seconds, double firstFrameSeconds,
                              double platformStartSeconds, int visitorAgents, Boolean sameAsSingleThread, Double mota,
                              Double idf1, String error, List<String> failedAttempts, List<Double> repeatsMsPerFrame) {
        public Measurement {
            failedAttempts = List.copyOf(failedAttempts);
            repeatsMsPerFrame = List.copyOf(repeatsMsPerFrame);
        }

        /** Wall time per frame over the whole run. */
        public double msPerFrame() {
            return error == null && frames > 0 ? 1000 * seconds / frames : Double.NaN;
        }

        /** Wall time per frame after the first frame: the steady state, without start-up. */
        public double steadyMsPerFrame() {
            return error == null && frames > 1 ? 1000 * (seconds - firstFrameSeconds) / (frames - 1) : Double.NaN;
        }

        Measurement with(List<String> failures, List<Double> repeats) {
            return new Measurement(objects, mode, frames, seconds, firstFrameSeconds, platformStartSeconds, visitorAgents,
                    sameAsSingleThread, mota, idf1, error, failures, repeats);
        }
    }

    /**
     * @param fork       measure each (objects, mode) in a fresh JVM: JADE keeps the AMS and DF of every stopped
     *                   platform alive in its JVM, and after some 50 platforms the agents' start hung; a JVM per
     *                   point also gives every mode the same warm-up
     * @param runTimeout seconds an agent run may take before it counts as hung (a failed attempt)
     */
    public record Options(List<Integer> objects, int frames, int repeats, long seed, int port, Path out, Path config,
                          List<String> modes, boolean fork, int runTimeout) {
        public Options(List<Integer> objects, int frames, int repeats, long seed, int port, Path out, Path config, List<String> modes) {
            this(objects, frames, repeats, seed, port, out, config, modes, false, 300);
        }

        public static Options fromSystem() {
            List<Integer> n = new ArrayList<>();
            for (String s : MotBenchmark.list(MotBenchmark.prop("bench.timing.objects", "10,50,100,200,400,700"))) {
                int v = Integer.parseInt(s);
                if (v < 1) throw new IllegalArgumentException("bench.timing.objects: " + v + " must be >= 1");
                n.add(v);
            }
            int frames = Integer.parseInt(MotBenchmark.prop("bench.timing.frames", "200"));
            if (frames < 2) throw new IllegalArgumentException("bench.timing.frames must be >= 2");
            int repeats = Integer.parseInt(MotBenchmark.prop("bench.timing.repeats", "5"));
            if (repeats < 1) throw new IllegalArgumentException("bench.timing.repeats must be >= 1");
            String cfg = MotBenchmark.prop("bench.config", "");
            Path config = !cfg.isEmpty() ? Path.of(cfg) : Files.isRegularFile(Path.of("agents.properties")) ? Path.of("agents.properties") : null;
            List<String> modes = new ArrayList<>();
            for (String m : MotBenchmark.prop("bench.timing.modes", String.join(";", MODES)).split(";")) {
                if (!MODES.contains(m.strip())) {
                    throw new IllegalArgumentException("bench.timing.modes: '" + m + "' is not one of " + MODES + " (separate with ;)");
                }
                modes.add(m.strip());
            }
            return new Options(n, frames, repeats, Long.parseLong(MotBenchmark.prop("bench.timing.seed", "42")),
                    Integer.parseInt(MotBenchmark.prop("bench.timing.port", "1199")),
                    Path.of(MotBenchmark.prop("bench.out", "target/benchmark")), config, modes,
                    Boolean.parseBoolean(MotBenchmark.prop("bench.timing.fork", "true")),
                    Integer.parseInt(MotBenchmark.prop("bench.timing.run-timeout-s", "300")));
        }
    }

    /** Where progress goes: the progress bar in the parent, stdout lines ({@value #STEP}) in a forked child. */
    interface Steps {
        long getCurrent();

        void stepTo(long n);

        default void stepBy(long n) { stepTo(getCurrent() + n); }

        default void setExtraMessage(String m) {}
    }

    static final String STEP = "@step ";

    private final Options options;
    private final Settings base;
    private Steps bar;

    TimingBenchmark(Options options, Settings base) {
        this.options = options;
        this.base = base;
    }

    public static void main(String[] args) {
        BenchmarkMain.exit("timing benchmark", () -> {
            Options o = Options.fromSystem();
            OpenCv.load();
            Platform.quietLogging(false);
            TimingBenchmark t = new TimingBenchmark(o, o.config() == null ? Settings.empty() : Settings.load(o.config()));
            if (args.length > 0 && args[0].equals(CHILD)) {
                int code = t.child(Integer.parseInt(args[1]), args[2], args[3].equals("-") ? null : Path.of(args[3]), Path.of(args[4]));
                System.out.flush();
                System.err.flush();
                // JADE's shutdown hooks can hang on a stopped platform; the result is written, so halt.
                Runtime.getRuntime().halt(code);
            }
            return t.run();
        });
    }

    static final String CHILD = "--child";

    /** A forked JVM's work: warm up, measure one (objects, mode), write the measurement as JSON. */
    int child(int objects, String mode, Path singleResults, Path json) {
        long[] done = {0, -1};
        bar = new Steps() {
            @Override public long getCurrent() { return done[0]; }

            @Override
            public void stepTo(long n) {
                done[0] = n;
                if (n / 10 != done[1] / 10) {
                    System.out.println(STEP + n);
                    System.out.flush();
                    done[1] = n;
                }
            }
        };
        Path dir = options.out().resolve("timing");
        SyntheticScene warm = SyntheticScene.generate(WARM_UP_OBJECTS, WARM_UP_FRAMES, options.seed());
        Path warmDir = dir.resolve("warm-up");
        measureOnce(warm, warmDir, mode, warmDir.resolve(slug(mode) + "-" + objects + ".txt"), null);
        bar.stepTo(0);
        SyntheticScene scene = SyntheticScene.generate(objects, options.frames(), options.seed());
        Measurement m = measure(scene, dir.resolve("scenes").resolve(scene.name()), mode, resultsFile(dir, mode, scene), singleResults);
        try {
            EXCHANGE.writeValue(json.toFile(), m);
        } catch (IOException e) {
            System.err.println("timing benchmark: cannot write " + json + ": " + e.getMessage());
            return 2;
        }
        return 0;
    }

    /** Child to parent: NaN is a legal double there (not standard JSON, hence its own mapper). */
    static final com.fasterxml.jackson.databind.ObjectMapper EXCHANGE = com.fasterxml.jackson.databind.json.JsonMapper.builder()
            .enable(com.fasterxml.jackson.core.json.JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS).build();

    static Path resultsFile(Path dir, String mode, SyntheticScene scene) {
        return dir.resolve("results").resolve(slug(mode)).resolve(scene.name() + ".txt");
    }

    /** Runs {@link #child} in a fresh JVM with this JVM's options, relaying its progress to the bar. */
    private Measurement forked(SyntheticScene scene, String mode, Path singleResults) {
        Path dir = options.out().resolve("timing");
        Path json = dir.resolve("children").resolve(scene.name() + "-" + slug(mode) + ".json");
        Path log = dir.resolve("children").resolve(scene.name() + "-" + slug(mode) + ".log");
        long start = bar.getCurrent();
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.addAll(java.lang.management.ManagementFactory.getRuntimeMXBean().getInputArguments());
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(TimingBenchmark.class.getName());
        cmd.add(CHILD);
        cmd.add(Integer.toString(scene.objects()));
        cmd.add(mode);
        cmd.add(singleResults == null ? "-" : singleResults.toString());
        cmd.add(json.toString());
        try {
            Files.createDirectories(json.getParent());
            Files.deleteIfExists(json);
            Process p = new ProcessBuilder(cmd).redirectError(log.toFile()).start();
            try (var in = new java.io.BufferedReader(new java.io.InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
                String line;
                while ((line = in.readLine()) != null) {
                    if (line.startsWith(STEP)) bar.stepTo(start + Long.parseLong(line.substring(STEP.length()).strip()));
                }
            }
            long limit = (long) options.runTimeout() * (options.repeats() + ATTEMPTS + 1);
            if (!p.waitFor(limit, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                return failed(scene, mode, start, new IllegalStateException("forked JVM did not finish in " + limit + " s; log " + log));
            }
            bar.stepTo(start + (long) scene.frames() * options.repeats());
            if (p.exitValue() != 0 || !Files.isRegularFile(json)) {
                return failed(scene, mode, start, new IllegalStateException("forked JVM exited with " + p.exitValue() + "; log " + log));
            }
            return EXCHANGE.readValue(json.toFile(), Measurement.class);
        } catch (IOException e) {
            return failed(scene, mode, start, e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return failed(scene, mode, start, e);
        }
    }

    static final int WARM_UP_FRAMES = 50, WARM_UP_OBJECTS = 100;

    int run() {
        Double loadAtStart = ReportWriter.loadAverage();
        Path dir = options.out().resolve("timing");
        long total = (long) WARM_UP_FRAMES * options.modes().size()
                + (long) options.objects().size() * options.modes().size() * options.frames() * options.repeats();
        System.err.printf(Locale.ROOT, "timing benchmark: objects %s, %d frames, %d repeats, modes %s; output %s%n",
                options.objects(), options.frames(), options.repeats(), options.modes(), options.out());
        List<Measurement> all = new ArrayList<>();
        if (options.fork()) total -= (long) WARM_UP_FRAMES * options.modes().size(); // children warm up off the bar
        try (ProgressBar pb = Progress.bar("timing", total)) {
            bar = new Steps() {
                @Override public long getCurrent() { return pb.getCurrent(); }
                @Override public void stepTo(long n) { pb.stepTo(n); }
                @Override public void setExtraMessage(String m) { pb.setExtraMessage(m); }
            };
            // Warm-up, not measured: class loading and JIT would otherwise be charged to the first mode.
            SyntheticScene warm = SyntheticScene.generate(WARM_UP_OBJECTS, WARM_UP_FRAMES, options.seed());
            Path warmDir = dir.resolve("warm-up");
            warm.write(warmDir);
            if (!options.fork()) {
                for (String mode : options.modes()) {
                    pb.setExtraMessage("warm-up, " + mode);
                    measureOnce(warm, warmDir, mode, warmDir.resolve(slug(mode) + ".txt"), null);
                }
            }
            for (int n : options.objects()) {
                SyntheticScene scene = SyntheticScene.generate(n, options.frames(), options.seed());
                Path sceneDir = dir.resolve("scenes").resolve(scene.name());
                scene.write(sceneDir);
                Path single = null;
                for (String mode : options.modes()) {
                    Path results = resultsFile(dir, mode, scene);
                    pb.setExtraMessage(n + " objects, " + mode);
                    Measurement m = options.fork() ? forked(scene, mode, single) : measure(scene, sceneDir, mode, results, single);
                    if (mode.equals(SINGLE) && m.error() == null) single = results;
                    all.add(m);
                }
            }
        } finally {
            bar = null;
        }
        String generated = ZonedDateTime.now(ZoneOffset.UTC).format(DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm 'UTC'"));
        write(options, generated, ReportWriter.machine(loadAtStart), all, options.out());
        for (Measurement m : all) {
            System.err.printf(Locale.ROOT, "%4d objects  %-26s %9.2f ms/frame (%.2f after the first)%s%n", m.objects(), m.mode(),
                    m.msPerFrame(), m.steadyMsPerFrame(), m.error() == null ? "" : "  FAILED: " + m.error());
        }
        System.err.println("timing benchmark: " + options.out().resolve("timing.md"));
        return all.stream().anyMatch(m -> m.error() != null) ? 1 : 0;
    }

    static String slug(String mode) {
        return mode.replace(", ", "-").replace(' ', '-');
    }

    static final int ATTEMPTS = 5;

    /**
     * Measures one mode on one scene {@code repeats} times and keeps the median run (by steady-state time per
     * frame). A failed agent run is started again, at most {@value #ATTEMPTS} times in a row, and every failure
     * is kept for the report: the agents' start has a race (docs/benchmark.md) that a benchmark must not hide.
     */
    private Measurement measure(SyntheticScene scene, Path sceneDir, String mode, Path results, Path singleResults) {
        List<String> failures = new ArrayList<>();
        List<Measurement> ok = new ArrayList<>();
        int failuresInARow = 0;
        while (ok.size() < options.repeats()) {
            long start = bar.getCurrent();
            Measurement m = measureOnce(scene, sceneDir, mode, results, singleResults);
            if (m.error() == null) {
                ok.add(m);
                failuresInARow = 0;
                continue;
            }
            bar.stepTo(start);
            failures.add(m.error());
            if (++failuresInARow >= ATTEMPTS || mode.equals(SINGLE)) {
                bar.stepBy((long) (options.repeats() - ok.size()) * scene.frames());
                return m.with(failures, ok.stream().map(Measurement::steadyMsPerFrame).toList());
            }
        }
        List<Double> repeats = ok.stream().map(Measurement::steadyMsPerFrame).toList();
        List<Measurement> sorted = new ArrayList<>(ok);
        sorted.sort((a, b) -> Double.compare(a.steadyMsPerFrame(), b.steadyMsPerFrame()));
        // The files of the median run are the last run's; results are deterministic, and "same" holds for every run.
        Boolean same = ok.stream().allMatch(x -> x.sameAsSingleThread() == null) ? null
                : ok.stream().allMatch(x -> Boolean.TRUE.equals(x.sameAsSingleThread()));
        Measurement median = sorted.get(sorted.size() / 2);
        return new Measurement(median.objects(), median.mode(), median.frames(), median.seconds(), median.firstFrameSeconds(),
                median.platformStartSeconds(), median.visitorAgents(), same, median.mota(), median.idf1(), null, failures, repeats);
    }

    Measurement measureOnce(SyntheticScene scene, Path sceneDir, String mode, Path results, Path singleResults) {
        long start = bar.getCurrent();
        AtomicLong firstFrame = new AtomicLong();
        try {
            Files.createDirectories(results.getParent());
            Settings s = base.with("analysis.visitor-agents", Boolean.toString(!mode.equals(AGENTS_NO_VISITOR)));
            RunSpec spec = new RunSpec(null, sceneDir.resolve("det").resolve("det.txt"), sceneDir.resolve("seqinfo.ini"), scene.name(), 0);
            ConfiguredPipeline pipeline = new ConfiguredPipeline(spec, s); // reads det.txt: outside the measured time
            RunContext ctx = new RunContext(pipeline, null, results, p -> {
                firstFrame.compareAndSet(0, System.nanoTime());
                bar.stepTo(start + Math.min(p.frame(), scene.frames()));
            });
            double seconds, platformStart = Double.NaN;
            long t0;
            Map<String, Map<String, Object>> stats;
            if (mode.equals(SINGLE)) {
                t0 = System.nanoTime();
                stats = SingleThreadRunner.run(ctx);
                seconds = (System.nanoTime() - t0) / 1e9;
            } else {
                long p0 = System.nanoTime();
                Platform platform = Platform.start(PlatformConfig.from(s).withPort(options.port()));
                try {
                    t0 = System.nanoTime();
                    platformStart = (t0 - p0) / 1e9;
                    platform.startTracker(ctx);
                    stats = ctx.done().get(options.runTimeout(), TimeUnit.SECONDS);
                    seconds = (System.nanoTime() - t0) / 1e9;
                } finally {
                    platform.close();
                }
            }
            bar.stepTo(start + scene.frames());
            double first = firstFrame.get() == 0 ? Double.NaN : (firstFrame.get() - t0) / 1e9;
            int frames = intStat(stats, "vt-motion-detection", "frames");
            int visitorAgents = intStat(stats, "vt-control", "visitor_agents_created");
            Boolean same = singleResults == null ? null : Files.mismatch(singleResults, results) == -1;
            MotMetrics m = new MotScorer().scoreFiles(sceneDir.resolve("gt").resolve("gt.txt"), results);
            return new Measurement(scene.objects(), mode, frames, seconds, first, platformStart, visitorAgents, same,
                    m.mota(), m.idf1(), null, List.of(), List.of());
        } catch (java.util.concurrent.ExecutionException e) {
            return failed(scene, mode, start, e.getCause() == null ? e : e.getCause());
        } catch (TimeoutException e) {
            return failed(scene, mode, start, new IllegalStateException("hung: no result after " + options.runTimeout() + " s"));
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
        return new Measurement(scene.objects(), mode, 0, Double.NaN, Double.NaN, Double.NaN, 0, null, null, null, msg,
                List.of(), List.of());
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
            opts.put("repeats", o.repeats());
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
                r.put("ms_per_frame_after_first", finite(m.steadyMsPerFrame()));
                r.put("first_frame_seconds", finite(m.firstFrameSeconds()));
                r.put("repeats_ms_per_frame_after_first", m.repeatsMsPerFrame());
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
            if (m.error() == null) series.computeIfAbsent(m.mode(), k -> new TreeMap<>()).put(m.objects(), m.steadyMsPerFrame());
        }
        Charts.timing(series, out.resolve("timing.png"));
    }

    static String markdown(Options o, String generated, Map<String, Object> machine, List<Measurement> all) {
        StringBuilder md = new StringBuilder("# Running time with and without agents\n\n");
        md.append("Generated ").append(generated).append(" on ").append(ReportWriter.machineLine(machine)).append(".\n\n");
        md.append(String.format(Locale.ROOT, "Synthetic scenes (`SyntheticScene`, seed %d): N boxes at constant velocity, bouncing off "
                + "the border, detection noise σ = %.1f px, %d frames at %.0f fps, det.txt input (no pixels, so no histograms). "
                + "Median of %d runs. *ms/frame*: wall time from the start of the run (agents: `startTracker`) to the results "
                + "file, over the frames; *after 1st*: the same without the first frame, i.e. the steady state without the "
                + "agents' start; *× single*: steady state over the single-thread's. *1st frame ms*: start to the first frame's "
                + "tracks (agents: creating the agents and their directory look-ups). The JADE platform's own start is excluded "
                + "and shown apart. Visitor agents: one JADE agent per visitor, at most `analysis.visitor-agents-max`. "
                + "Same: results file byte-identical to the single-thread run's. MOTA/IDF1 against the scene's own ground truth "
                + "(a check that the tracker tracked, not a benchmark figure).\n\n",
                o.seed(), SyntheticScene.NOISE_PX, o.frames(), SyntheticScene.FRAME_RATE, o.repeats()));
        md.append("| objects | mode | ms/frame | after 1st | × single | 1st frame ms | platform start s | visitor agents | same | MOTA | IDF1 |\n");
        md.append("|---:|---|---:|---:|---:|---:|---:|---:|---|---:|---:|\n");
        Map<Integer, Double> single = new TreeMap<>();
        for (Measurement m : all) if (m.mode().equals(SINGLE) && m.error() == null) single.put(m.objects(), m.steadyMsPerFrame());
        for (Measurement m : all) {
            if (m.error() != null) {
                md.append("| ").append(m.objects()).append(" | ").append(m.mode()).append(" | failed: ")
                        .append(m.error().replace('|', '/')).append(" | | | | | | | | |\n");
                continue;
            }
            Double s = single.get(m.objects());
            md.append("| ").append(m.objects()).append(" | ").append(m.mode())
                    .append(" | ").append(f2(m.msPerFrame()))
                    .append(" | ").append(f2(m.steadyMsPerFrame()))
                    .append(" | ").append(s == null || m.mode().equals(SINGLE) ? "1" : f2(m.steadyMsPerFrame() / s))
                    .append(" | ").append(f2(1000 * m.firstFrameSeconds()))
                    .append(" | ").append(f2(m.platformStartSeconds()))
                    .append(" | ").append(m.visitorAgents())
                    .append(" | ").append(m.sameAsSingleThread() == null ? "–" : m.sameAsSingleThread() ? "yes" : "**no**")
                    .append(" | ").append(ReportWriter.pct(m.mota() == null ? Double.NaN : m.mota()))
                    .append(" | ").append(ReportWriter.pct(m.idf1() == null ? Double.NaN : m.idf1())).append(" |\n");
        }
        long retried = all.stream().filter(m -> !m.failedAttempts().isEmpty()).count();
        if (retried > 0) {
            md.append("\nAgent runs that failed and were started again (the agents' start-up race, docs/benchmark.md): ");
            List<String> l = new ArrayList<>();
            for (Measurement m : all) {
                if (m.failedAttempts().isEmpty()) continue;
                TreeMap<String, Integer> kinds = new TreeMap<>();
                m.failedAttempts().forEach(f -> kinds.merge(f, 1, Integer::sum));
                List<String> k = new ArrayList<>();
                kinds.forEach((msg, c) -> k.add(c + " × \"" + msg + "\""));
                l.add(m.objects() + " objects, " + m.mode() + ": " + String.join(", ", k));
            }
            md.append(String.join("; ", l)).append(".\n");
        }
        md.append("\nPlot: `timing.png` (steady state, log-log). Measured on a shared machine: other jobs add noise.\n");
        return md.toString();
    }

    private static String f2(double x) {
        return Double.isFinite(x) ? String.format(Locale.ROOT, "%.2f", x) : "–";
    }

    private static Double finite(double x) {
        return Double.isFinite(x) ? x : null;
    }
}

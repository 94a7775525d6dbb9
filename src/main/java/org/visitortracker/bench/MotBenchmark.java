package org.visitortracker.bench;

import me.tongfei.progressbar.ProgressBar;
import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;
import org.visitortracker.core.detect.DetectorConfig;
import org.visitortracker.core.track.TrackerConfig;
import org.visitortracker.cv.OpenCv;
import org.visitortracker.metrics.MotEvaluator;
import org.visitortracker.metrics.MotMetrics;
import org.visitortracker.metrics.MotScorer;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotRow;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.pipeline.RunSpec;
import org.visitortracker.pipeline.SingleThreadRunner;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.ZoneOffset;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/**
 * The MOTChallenge benchmark ({@code mvn -Pbenchmark verify}, docs/benchmark.md): runs the single-thread
 * runner (the agents' core, in one thread) over the sequences of a MOT root, on their det.txt boxes
 * ("public") and on their frames ("video"), scores each with {@link MotScorer}, sweeps the similarity
 * threshold as the paper's Table 2 does, and writes {@code <out>/<config>/data/<SEQ>.txt} (the submission
 * layout), {@code summary.json}, {@code report.md} and PNG plots.
 *
 * <p>Options are system properties: {@code mot.root}, {@code mot.sequences}, {@code mot.detections}
 * (video|public), {@code thresholds}, {@code bench.out}, {@code bench.max-frames}, {@code bench.config},
 * {@code bench.videos}, {@code bench.sweep}; see {@link Options#fromSystem()}.
 */
public final class MotBenchmark {
    public static final String PUBLIC = "public", VIDEO = "video";
    static final String VISITOR_PUBLIC = "visitor-public", PAPER_PUBLIC = "paper-public",
            VISITOR_VIDEO = "visitor-video", PAPER_VIDEO = "paper-video",
            VISITOR_PUBLIC_OFFLINE = "visitor-public-offline", VISITOR_VIDEO_OFFLINE = "visitor-video-offline";
    /** The benchmark's own configurations, in report order. */
    static final List<String> CONFIGS = List.of(VISITOR_PUBLIC, PAPER_PUBLIC, VISITOR_VIDEO, PAPER_VIDEO,
            VISITOR_PUBLIC_OFFLINE, VISITOR_VIDEO_OFFLINE);
    /** The offline refinement (docs/tracker.md, "Offline refinement"): reported apart from the online runs. */
    static final Map<String, String> OFFLINE = Map.of("tracker.method", "visitor", "tracker.interpolate", "true");

    /**
     * @param modes     public and/or video; empty = public for every sequence with a det.txt plus video for those with frames
     * @param videos    sequence name to a video standing in for its img1/ (PETS09-S2L1 = the demo video)
     * @param maxFrames 0 = whole sequences; otherwise gt is cut to the frames run, for quick looks only
     */
    public record Options(Path root, List<String> sequences, Set<String> modes, List<Double> thresholds, Path out,
                          int maxFrames, Path config, Map<String, String> videos, boolean sweep,
                          Map<String, Path> external) {

        public static Options fromSystem() {
            String modeText = prop("mot.detections", "");
            Set<String> modes = new LinkedHashSet<>(list(modeText));
            for (String m : modes) {
                if (!m.equals(PUBLIC) && !m.equals(VIDEO)) {
                    throw new IllegalArgumentException("mot.detections: '" + m + "' is neither video nor public");
                }
            }
            List<Double> thresholds = new ArrayList<>();
            for (String t : list(prop("thresholds", "0.65,0.7,0.75,0.8,0.9"))) {
                double v;
                try {
                    v = Double.parseDouble(t);
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException("thresholds: '" + t + "' is not a number");
                }
                if (!(v >= -1 && v <= 1)) throw new IllegalArgumentException("thresholds: " + t + " is outside -1..1 (a correlation)");
                thresholds.add(v);
            }
            thresholds.sort(null);
            Map<String, String> videos = new LinkedHashMap<>();
            for (String kv : list(prop("bench.videos", "PETS09-S2L1=data/vtest.avi"))) {
                int eq = kv.indexOf('=');
                if (eq <= 0) throw new IllegalArgumentException("bench.videos: '" + kv + "' is not SEQ=VIDEO");
                videos.put(kv.substring(0, eq).strip(), kv.substring(eq + 1).strip());
            }
            int maxFrames;
            try {
                maxFrames = Integer.parseInt(prop("bench.max-frames", "0"));
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("bench.max-frames: not a whole number");
            }
            if (maxFrames < 0) throw new IllegalArgumentException("bench.max-frames must be >= 0");
            String cfg = prop("bench.config", "");
            Path config = !cfg.isEmpty() ? Path.of(cfg) : Files.isRegularFile(Path.of("agents.properties")) ? Path.of("agents.properties") : null;
            return new Options(Path.of(prop("mot.root", "../shared/mot15/train")), list(prop("mot.sequences", "")), modes,
                    thresholds, Path.of(prop("bench.out", "target/benchmark")), maxFrames, config, videos,
                    Boolean.parseBoolean(prop("bench.sweep", "true")),
                    ExternalResults.parse(prop("bench.external", ""), CONFIGS));
        }

        Map<String, Object> toMap() {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("mot.root", ReportWriter.shown(root));
            m.put("mot.sequences", sequences.isEmpty() ? "all" : String.join(",", sequences));
            m.put("mot.detections", modes.isEmpty() ? "default (public for every sequence, video for those with frames)" : String.join(",", modes));
            m.put("thresholds", thresholds);
            m.put("bench.max-frames", maxFrames);
            m.put("bench.config", config == null ? null : config.toString());
            m.put("bench.videos", videos);
            m.put("bench.sweep", sweep);
            Map<String, String> ext = new LinkedHashMap<>();
            external.forEach((k, v) -> ext.put(k, ReportWriter.shown(v)));
            m.put("bench.external", ext);
            return m;
        }
    }

    /** A blank property counts as unset: Maven passes {@code -Dmot.sequences=} through as "". */
    static String prop(String key, String def) {
        String v = System.getProperty(key);
        return v == null || v.isBlank() ? def : v.strip();
    }

    static List<String> list(String csv) {
        return Arrays.stream(csv.split(",")).map(String::strip).filter(s -> !s.isEmpty()).toList();
    }

    /** A run to do: configuration name, sequence, mode, settings over the base, results file. */
    record Planned(String config, BenchSequence seq, String mode, Map<String, String> overrides, Path results) {
        String key() {
            return seq.name() + "|" + mode + "|" + new TreeMap<>(overrides);
        }
    }

    private final Options options;
    private final Settings base;
    private final Map<String, RunResult> done = new LinkedHashMap<>();
    private final List<String> notes = new ArrayList<>();
    private ProgressBar bar;

    MotBenchmark(Options options, Settings base) {
        this.options = options;
        this.base = base;
    }

    public static void main(String[] args) {
        BenchmarkMain.exit("benchmark", () -> run(Options.fromSystem()));
    }

    /** Runs the whole benchmark; 0 when every run succeeded, 1 when one failed (the report says which). */
    public static int run(Options o) {
        Settings base = o.config() == null ? Settings.empty() : Settings.load(o.config());
        // Up front, so a missing native library stops the benchmark before the first run, not in the middle.
        OpenCv.load();
        return new MotBenchmark(o, base).runAll();
    }

    int runAll() {
        Double loadAtStart = ReportWriter.loadAverage();
        List<BenchSequence> seqs = BenchSequence.discover(options.root(), options.sequences(), options.videos());
        boolean wantPublic = options.modes().isEmpty() || options.modes().contains(PUBLIC);
        boolean wantVideo = options.modes().isEmpty() || options.modes().contains(VIDEO);
        List<BenchSequence> publicSeqs = new ArrayList<>(), videoSeqs = new ArrayList<>();
        for (BenchSequence s : seqs) {
            if (wantPublic && s.hasDetections()) publicSeqs.add(s);
            if (wantVideo && s.hasFrames()) videoSeqs.add(s);
        }
        if (wantPublic) {
            List<String> noDet = seqs.stream().filter(s -> !s.hasDetections()).map(BenchSequence::name).toList();
            if (!noDet.isEmpty()) notes.add("No det/det.txt, so no public run: " + String.join(", ", noDet) + ".");
        }
        if (options.modes().contains(VIDEO)) {
            List<String> noFrames = seqs.stream().filter(s -> !s.hasFrames()).map(BenchSequence::name).toList();
            if (!noFrames.isEmpty()) notes.add("No frames (img1/ or a video), so no video run: " + String.join(", ", noFrames) + ".");
        }
        if (publicSeqs.isEmpty() && videoSeqs.isEmpty()) {
            throw new IllegalArgumentException("nothing to run under " + options.root() + " for mot.detections="
                    + (options.modes().isEmpty() ? "default" : String.join(",", options.modes())));
        }

        TrackerConfig baseTracker = TrackerConfig.from(base);
        String baseThreshold = ReportWriter.threshold(baseTracker.similarityThreshold());
        String baseDetector = methodName(DetectorConfig.from(base).method());
        Map<String, String> configs = new LinkedHashMap<>();
        configs.put(VISITOR_PUBLIC, "Our tracker (`tracker.method=visitor`) on `det/det.txt` boxes alone: no pixels, so no colour histograms");
        configs.put(PAPER_PUBLIC, "The paper's tracker (`tracker.method=paper`) on `det/det.txt` boxes alone: no pixels, so no "
                + "histograms and the paper's IoU fallback decides every match (not the paper's setting, a baseline)");
        configs.put(VISITOR_VIDEO, "Our tracker (`tracker.method=visitor`) from the frames, `detector.method=" + baseDetector + "`");
        configs.put(PAPER_VIDEO, "The paper's pipeline from the frames: `tracker.method=paper`, `detector.method=contour` (MOG2 + contours), "
                + "`histogram.parts=1` (one histogram of the whole box), `tracker.similarity-threshold=" + baseThreshold + "`");

        configs.put(VISITOR_PUBLIC_OFFLINE, "As `visitor-public`, with the offline refinement (`tracker.interpolate=true`: gaps filled, "
                + "boxes smoothed at the end of the stream). Not online; reported apart");
        configs.put(VISITOR_VIDEO_OFFLINE, "As `visitor-video`, with the offline refinement (`tracker.interpolate=true`). Not online; reported apart");
        for (Map.Entry<String, Path> e : options.external().entrySet()) {
            configs.put(e.getKey(), "Another tracker's results from `" + ReportWriter.shown(e.getValue()) + "` (`bench.external`): "
                    + "not run by the benchmark, scored by the same scorer; no fps");
        }

        Path out = options.out();
        List<Planned> plan = new ArrayList<>();
        for (BenchSequence s : publicSeqs) {
            plan.add(planned(VISITOR_PUBLIC, s, PUBLIC, Map.of("tracker.method", "visitor")));
            plan.add(planned(PAPER_PUBLIC, s, PUBLIC, Map.of("tracker.method", "paper")));
            plan.add(planned(VISITOR_PUBLIC_OFFLINE, s, PUBLIC, OFFLINE));
        }
        for (BenchSequence s : videoSeqs) {
            plan.add(planned(VISITOR_VIDEO, s, VIDEO, Map.of("tracker.method", "visitor")));
            plan.add(planned(PAPER_VIDEO, s, VIDEO, paperVideo(baseThreshold)));
            plan.add(planned(VISITOR_VIDEO_OFFLINE, s, VIDEO, OFFLINE));
        }
        List<Planned> paperSweep = new ArrayList<>();
        List<Planned> visitorProbe = new ArrayList<>();
        boolean sweep = options.sweep() && !videoSeqs.isEmpty() && !options.thresholds().isEmpty();
        if (sweep) {
            for (double t : options.thresholds()) {
                for (BenchSequence s : videoSeqs) {
                    paperSweep.add(planned("sweep/paper-video-t" + ReportWriter.threshold(t), s, VIDEO,
                            paperVideo(ReportWriter.threshold(t))));
                }
            }
            // Our tracker's probe: the extreme thresholds first; the rest only if they differ.
            for (double t : List.of(options.thresholds().get(0), options.thresholds().get(options.thresholds().size() - 1))) {
                for (BenchSequence s : videoSeqs) visitorProbe.add(visitorSweep(s, t));
                if (options.thresholds().size() == 1) break;
            }
        } else if (options.sweep() && videoSeqs.isEmpty()) {
            notes.add("Table 2 (threshold sweep) needs frames; no sequence with frames was run.");
        }

        System.err.printf(Locale.ROOT, "benchmark: %d sequences (%d with frames), %d runs planned; output %s%n",
                seqs.size(), videoSeqs.size(), plan.size() + paperSweep.size() + visitorProbe.size(), out);
        long total = 0;
        for (Planned p : plan) total += expectedFrames(p);
        for (Planned p : paperSweep) total += expectedFrames(p);
        for (Planned p : visitorProbe) total += expectedFrames(p);

        List<RunResult> results = new ArrayList<>();
        List<SweepPoint> points = new ArrayList<>();
        Map<String, String> thresholdNotes = new LinkedHashMap<>();
        try (ProgressBar pb = Progress.bar("MOT benchmark", total)) {
            bar = pb;
            for (Planned p : plan) results.add(execute(p));
            for (Planned p : paperSweep) points.add(new SweepPoint("paper", p.seq().name(), threshold(p), execute(p)));
            List<SweepPoint> probe = new ArrayList<>();
            for (Planned p : visitorProbe) probe.add(new SweepPoint("visitor", p.seq().name(), threshold(p), execute(p)));
            if (!probe.isEmpty()) {
                boolean same = probe.size() > videoSeqs.size() && sameResults(probe, videoSeqs.size());
                points.addAll(probe);
                if (same) {
                    thresholdNotes.put("visitor", "`tracker.similarity-threshold` has no effect on our tracker here: its results "
                            + "at " + ReportWriter.threshold(options.thresholds().get(0)) + " and "
                            + ReportWriter.threshold(options.thresholds().get(options.thresholds().size() - 1))
                            + " are byte-identical on every sequence (it weighs appearance into the association cost "
                            + "instead of gating on a threshold), so the other thresholds were not run.");
                } else {
                    List<Planned> rest = new ArrayList<>();
                    for (double t : options.thresholds().subList(1, Math.max(1, options.thresholds().size() - 1))) {
                        for (BenchSequence s : videoSeqs) rest.add(visitorSweep(s, t));
                    }
                    long extra = 0;
                    for (Planned p : rest) extra += expectedFrames(p);
                    pb.maxHint(pb.getMax() + extra);
                    for (Planned p : rest) points.add(new SweepPoint("visitor", p.seq().name(), threshold(p), execute(p)));
                }
            }
        } finally {
            bar = null;
        }
        for (Map.Entry<String, Path> e : options.external().entrySet()) {
            results.addAll(ExternalResults.score(e.getKey(), e.getValue(), seqs, out, notes));
        }

        BenchReport report = new BenchReport(
                ZonedDateTime.now(ZoneOffset.UTC).format(DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm 'UTC'")),
                ReportWriter.machine(loadAtStart), options.toMap(), configs, results, points, thresholdNotes, notes);
        ReportWriter.write(report, out);
        plots(report, out);
        for (String c : configs.keySet()) {
            MotMetrics all = ReportWriter.overall(report.runsOf(c));
            if (all != null) {
                double fps = ReportWriter.overallFps(report.runsOf(c));
                System.err.printf(Locale.ROOT, "%-22s OVERALL MOTA %5.1f  IDF1 %5.1f  HOTA %5.1f%s%n", c,
                        100 * all.mota(), 100 * all.idf1(), 100 * all.hota(),
                        Double.isNaN(fps) ? "" : String.format(Locale.ROOT, "  (%.1f fps)", fps));
            }
        }
        System.err.println("benchmark: report " + out.resolve("report.md"));
        long failed = results.stream().filter(RunResult::failed).count() + points.stream().filter(p -> p.result().failed()).count();
        if (failed > 0) System.err.println("benchmark: " + failed + " run(s) failed; see report.md");
        return failed > 0 ? 1 : 0;
    }

    private Planned planned(String config, BenchSequence s, String mode, Map<String, String> overrides) {
        return new Planned(config, s, mode, overrides, options.out().resolve(config).resolve("data").resolve(s.name() + ".txt"));
    }

    private Planned visitorSweep(BenchSequence s, double t) {
        return planned("sweep/visitor-video-t" + ReportWriter.threshold(t), s, VIDEO,
                Map.of("tracker.method", "visitor", "tracker.similarity-threshold", ReportWriter.threshold(t)));
    }

    private static Map<String, String> paperVideo(String threshold) {
        // the paper's whole-box histogram, not our torso-and-legs default
        return Map.of("tracker.method", "paper", "detector.method", "contour", "tracker.similarity-threshold", threshold,
                "histogram.parts", "1");
    }

    private static double threshold(Planned p) {
        return Double.parseDouble(p.overrides().get("tracker.similarity-threshold"));
    }

    static String methodName(DetectorConfig.Method m) {
        return m.name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    private int expectedFrames(Planned p) {
        int n = p.seq().info().length();
        return options.maxFrames() > 0 ? Math.min(n, options.maxFrames()) : n;
    }

    /** True when the first {@code perThreshold} points (lowest threshold) gave the same files as the last ones. */
    private static boolean sameResults(List<SweepPoint> probe, int perThreshold) {
        for (int i = 0; i < perThreshold; i++) {
            RunResult a = probe.get(i).result(), b = probe.get(probe.size() - perThreshold + i).result();
            if (a.failed() || b.failed()) return false;
            try {
                if (Files.mismatch(a.resultsFile(), b.resultsFile()) != -1) return false;
            } catch (IOException e) {
                return false;
            }
        }
        return true;
    }

    /** Runs one planned run, or copies the results of an identical one already done. */
    RunResult execute(Planned p) {
        RunResult same = done.get(p.key());
        if (same != null) {
            try {
                if (!same.failed()) {
                    Files.createDirectories(p.results().getParent());
                    Files.copy(same.resultsFile(), p.results(), StandardCopyOption.REPLACE_EXISTING);
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot copy " + same.resultsFile() + ": " + e.getMessage(), e);
            }
            bar.stepBy(expectedFrames(p));
            return same.as(p.config(), p.results());
        }
        RunResult r = runOnce(p);
        done.put(p.key(), r);
        return r;
    }

    private RunResult runOnce(Planned p) {
        bar.setExtraMessage(p.config() + " " + p.seq().name());
        long start = bar.getCurrent();
        int expected = expectedFrames(p);
        Map<String, String> overrides = new LinkedHashMap<>(p.overrides());
        try {
            ConfiguredPipeline pipeline;
            try {
                pipeline = new ConfiguredPipeline(spec(p), settings(overrides));
            } catch (ConfigException e) {
                // Our detector needs a ground-plane calibration; sequences without one run the paper's contour detector.
                if (!e.key().equals("detector.method") || !p.mode().equals(VIDEO)) throw e;
                overrides.put("detector.method", "contour");
                pipeline = new ConfiguredPipeline(spec(p), settings(overrides));
                notes.add(p.config() + " " + p.seq().name() + ": no ground-plane calibration for this sequence, so it ran "
                        + "`detector.method=contour` instead of the configured detector.");
            }
            Files.createDirectories(p.results().getParent());
            RunContext ctx = new RunContext(pipeline, null, p.results(), pr -> bar.stepTo(start + Math.min(pr.frame(), expected)));
            long t0 = System.nanoTime();
            Map<String, Map<String, Object>> stats = SingleThreadRunner.run(ctx);
            double seconds = (System.nanoTime() - t0) / 1e9;
            int frames = ((Number) stats.get("vt-motion-detection").get("frames")).intValue();
            bar.stepTo(start + expected);
            MotMetrics m = p.seq().hasGroundTruth() ? score(p.seq().groundTruth(), p.results(), frames) : null;
            return new RunResult(p.config(), p.seq().name(), p.mode(), overrides, frames, seconds, m, p.results(), null);
        } catch (RuntimeException | IOException e) {
            bar.stepTo(start + expected);
            String msg = e.getMessage() == null ? e.toString() : e.getMessage();
            System.err.println("\nbenchmark: " + p.config() + " " + p.seq().name() + " failed: " + msg);
            return new RunResult(p.config(), p.seq().name(), p.mode(), overrides, 0, Double.NaN, null, p.results(), msg);
        }
    }

    private RunSpec spec(Planned p) {
        return p.mode().equals(VIDEO)
                ? new RunSpec(p.seq().frames(), null, p.seq().seqinfo(), p.seq().name(), options.maxFrames())
                : new RunSpec(null, p.seq().detections(), p.seq().seqinfo(), p.seq().name(), options.maxFrames());
    }

    private Settings settings(Map<String, String> overrides) {
        Settings s = base;
        for (Map.Entry<String, String> e : overrides.entrySet()) s = s.with(e.getKey(), e.getValue());
        return s;
    }

    /** Whole sequences are scored as MOTChallenge does; a cut run (bench.max-frames) only against the frames it ran. */
    MotMetrics score(Path gt, Path results, int framesRun) {
        if (options.maxFrames() <= 0) return new MotScorer().scoreFiles(gt, results);
        List<MotRow> g = MotFile.read(gt).stream().filter(r -> r.frame() <= framesRun).toList();
        return new MotEvaluator().evaluate(g, MotFile.read(results));
    }

    static void plots(BenchReport r, Path out) {
        if (!r.sweep().isEmpty()) Charts.thresholdSweep(r.sweep(), out.resolve("threshold-sweep.png"));
        Map<String, Map<String, Double>> mota = new LinkedHashMap<>(), idf1 = new LinkedHashMap<>();
        for (String c : r.configs().keySet()) {
            for (RunResult run : r.runsOf(c)) {
                if (!run.scored()) continue;
                mota.computeIfAbsent(c, k -> new LinkedHashMap<>()).put(run.sequence(), 100 * run.metrics().mota());
                idf1.computeIfAbsent(c, k -> new LinkedHashMap<>()).put(run.sequence(), 100 * run.metrics().idf1());
            }
            MotMetrics all = ReportWriter.overall(r.runsOf(c));
            if (all != null) {
                mota.get(c).put("OVERALL", 100 * all.mota());
                idf1.get(c).put("OVERALL", 100 * all.idf1());
            }
        }
        if (!mota.isEmpty()) {
            Charts.bars("MOTA per sequence", "MOTA %", mota, out.resolve("mota.png"));
            Charts.bars("IDF1 per sequence", "IDF1 %", idf1, out.resolve("idf1.png"));
        }
    }
}

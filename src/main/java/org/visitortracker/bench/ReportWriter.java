package org.visitortracker.bench;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import org.visitortracker.metrics.MotMetrics;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * Writes {@code report.md} and {@code summary.json} of a benchmark. Ratios are shown in percent with one
 * decimal, as the MOTChallenge site shows them; the JSON keeps fractions (MotMetrics' own keys).
 */
public final class ReportWriter {
    static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    /** Sequences whose scores the paper's Table 4 reports: MOT15 test sequences, no public ground truth. */
    public static final List<String> PAPER_TABLE4 = List.of("AVG-TownCentre", "TUD-Crossing", "Venice-1");

    static final String HEADER = "| sequence | MOTA | IDF1 | HOTA | MOTP | IDSW | FP | FN | Recall | Precision | fps |\n"
            + "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";

    private ReportWriter() {}

    public static void write(BenchReport report, Path dir) {
        try {
            Files.createDirectories(dir);
            Files.writeString(dir.resolve("report.md"), markdown(report), StandardCharsets.UTF_8);
            JSON.writeValue(dir.resolve("summary.json").toFile(), json(report));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the report in " + dir + ": " + e.getMessage(), e);
        }
    }

    /** The overall row of a configuration: MotMetrics.combine over its scored sequences, null if none. */
    public static MotMetrics overall(List<RunResult> runs) {
        List<MotMetrics> scored = runs.stream().filter(RunResult::scored).map(RunResult::metrics).toList();
        return scored.isEmpty() ? null : MotMetrics.combine(scored);
    }

    /** Frames over wall seconds of every run that ran (scored or not). */
    public static double overallFps(List<RunResult> runs) {
        long frames = 0;
        double seconds = 0;
        for (RunResult r : runs) {
            if (r.failed()) continue;
            frames += r.frames();
            seconds += r.seconds();
        }
        return seconds > 0 ? frames / seconds : Double.NaN;
    }

    public static String markdown(BenchReport r) {
        StringBuilder md = new StringBuilder();
        md.append("# MOT benchmark\n\n");
        md.append("Generated ").append(r.generated()).append(" on ").append(machineLine(r.machine())).append(".\n");
        Object root = r.options().get("mot.root");
        if (root != null) md.append("MOT root `").append(root).append("`.\n");
        md.append("\nMOTA, IDF1, HOTA, MOTP (mean IoU of the matches), Recall and Precision in %; IDSW, FP, FN counts; "
                + "fps = frames / wall time of the single-thread run (decoding, detection and tracking, one thread). "
                + "OVERALL combines the scored sequences (counts summed, ratios recomputed, HOTA as TrackEval).\n");

        for (Map.Entry<String, String> c : r.configs().entrySet()) {
            List<RunResult> runs = r.runsOf(c.getKey());
            if (runs.isEmpty()) continue;
            md.append("\n## ").append(c.getKey()).append("\n\n").append(c.getValue()).append(". Results: `")
                    .append(c.getKey()).append("/data/<SEQ>.txt`.\n\n");
            md.append(HEADER);
            for (RunResult run : runs) md.append(row(run));
            MotMetrics all = overall(runs);
            long scored = runs.stream().filter(RunResult::scored).count();
            md.append(all == null
                    ? "| **OVERALL** | no scored sequence | | | | | | | | | " + num(overallFps(runs)) + " |\n"
                    : metricsRow("**OVERALL** (" + scored + " scored)", all, overallFps(runs)));
        }

        md.append(sideBySide(r));
        if (!r.sweep().isEmpty()) md.append(sweepTables(r));

        List<String> unscored = new ArrayList<>(new TreeSet<>(r.runs().stream()
                .filter(x -> !x.failed() && !x.scored()).map(RunResult::sequence).toList()));
        md.append("\n## What is not scored here\n\n");
        if (unscored.isEmpty()) {
            md.append("Every sequence run has public ground truth.\n");
        } else {
            md.append("No public ground truth (MOTChallenge holds it back): ").append(String.join(", ", unscored))
                    .append(". Their results are written in the submission layout above, to be scored by uploading them to "
                            + "motchallenge.net.\n");
        }
        List<String> present = PAPER_TABLE4.stream().filter(s -> r.runs().stream().anyMatch(x -> x.sequence().equals(s))).toList();
        md.append("\nThe paper's Table 4 (AVG-TownCentre, TUD-Crossing, Venice-1) uses MOT15 test sequences: "
                + "their figures cannot be checked locally. ");
        md.append(present.isEmpty()
                ? "None of them was under the MOT root of this run.\n"
                : "Submission files were written for " + String.join(", ", present) + ".\n");
        for (String n : r.notes()) md.append("\n").append(n).append("\n");
        return md.toString();
    }

    /**
     * OVERALL of every configuration on the same footing: only the scored sequences every one of them ran,
     * so that a configuration run on fewer sequences is not compared on a different set. Other trackers'
     * results ({@code bench.external}) join the det.txt family: the tools that make them run on det.txt.
     */
    static String sideBySide(BenchReport r) {
        Map<String, Map<String, RunResult>> scored = new LinkedHashMap<>();
        Map<String, String> modeOf = new LinkedHashMap<>();
        for (String c : r.configs().keySet()) {
            Map<String, RunResult> bySeq = new LinkedHashMap<>();
            for (RunResult run : r.runsOf(c)) if (run.scored()) bySeq.put(run.sequence(), run);
            if (bySeq.isEmpty()) continue;
            scored.put(c, bySeq);
            modeOf.put(c, bySeq.values().iterator().next().mode());
        }
        StringBuilder md = new StringBuilder();
        for (String family : List.of(MotBenchmark.PUBLIC, MotBenchmark.VIDEO)) {
            List<String> cs = scored.keySet().stream().filter(c -> modeOf.get(c).equals(family)
                    || family.equals(MotBenchmark.PUBLIC) && modeOf.get(c).equals(ExternalResults.MODE)).toList();
            if (!modeOf.containsValue(family) || cs.size() < 2) continue;
            TreeSet<String> common = new TreeSet<>(scored.get(cs.get(0)).keySet());
            for (String c : cs) common.retainAll(scored.get(c).keySet());
            if (common.isEmpty()) continue;
            md.append("\n## Side by side: ").append(family.equals(MotBenchmark.PUBLIC) ? "det.txt boxes" : "from the frames").append("\n\n")
                    .append("OVERALL on the ").append(common.size()).append(" sequences every configuration below scored (")
                    .append(String.join(", ", common)).append(").\n\n")
                    .append("| configuration | MOTA | IDF1 | HOTA | IDSW | FP | FN |\n|---|---:|---:|---:|---:|---:|---:|\n");
            for (String c : cs) {
                MotMetrics all = overall(common.stream().map(scored.get(c)::get).toList());
                md.append("| ").append(c).append(" | ").append(pct(all.mota())).append(" | ").append(pct(all.idf1())).append(" | ")
                        .append(pct(all.hota())).append(" | ").append(all.idsw()).append(" | ").append(all.fp()).append(" | ")
                        .append(all.fn()).append(" |\n");
            }
        }
        return md.toString();
    }

    private static String sweepTables(BenchReport r) {
        StringBuilder md = new StringBuilder();
        md.append("\n## Table 2: similarity-threshold sweep\n\n");
        md.append("MOTA and IDF1 (%) per `tracker.similarity-threshold`, on every sequence with frames. Plot: `threshold-sweep.png`.\n");
        Map<String, Map<String, TreeMap<Double, RunResult>>> by = sweepByMethod(r.sweep());
        for (Map.Entry<String, Map<String, TreeMap<Double, RunResult>>> m : by.entrySet()) {
            md.append("\n### ").append(m.getKey()).append("\n\n");
            List<String> seqs = new ArrayList<>(m.getValue().keySet());
            StringBuilder head = new StringBuilder("| threshold |");
            StringBuilder rule = new StringBuilder("|---:|");
            for (String s : seqs) {
                head.append(' ').append(s).append(" MOTA | ").append(s).append(" IDF1 |");
                rule.append("---:|---:|");
            }
            md.append(head).append('\n').append(rule).append('\n');
            TreeSet<Double> thresholds = new TreeSet<>();
            m.getValue().values().forEach(t -> thresholds.addAll(t.keySet()));
            for (double t : thresholds) {
                md.append("| ").append(threshold(t)).append(" |");
                for (String s : seqs) {
                    RunResult run = m.getValue().get(s).get(t);
                    if (run == null || run.failed()) md.append(run == null ? " | |" : " failed | |");
                    else if (!run.scored()) md.append(" no gt | |");
                    else md.append(' ').append(pct(run.metrics().mota())).append(" | ").append(pct(run.metrics().idf1())).append(" |");
                }
                md.append('\n');
            }
            String note = r.thresholdNotes().get(m.getKey());
            if (note != null) md.append('\n').append(note).append('\n');
        }
        for (Map.Entry<String, String> n : r.thresholdNotes().entrySet()) {
            if (!by.containsKey(n.getKey())) md.append("\n**").append(n.getKey()).append("**: ").append(n.getValue()).append('\n');
        }
        return md.toString();
    }

    static Map<String, Map<String, TreeMap<Double, RunResult>>> sweepByMethod(List<SweepPoint> sweep) {
        Map<String, Map<String, TreeMap<Double, RunResult>>> by = new LinkedHashMap<>();
        for (SweepPoint p : sweep) {
            by.computeIfAbsent(p.method(), k -> new TreeMap<>()).computeIfAbsent(p.sequence(), k -> new TreeMap<>())
                    .put(p.threshold(), p.result());
        }
        return by;
    }

    static String row(RunResult run) {
        if (run.failed()) return "| " + run.sequence() + " | failed: " + run.error().replace('|', '/') + " | | | | | | | | | |\n";
        if (!run.scored()) return "| " + run.sequence() + " | no public ground truth | | | | | | | | | " + num(run.fps()) + " |\n";
        return metricsRow(run.sequence(), run.metrics(), run.fps());
    }

    static String metricsRow(String name, MotMetrics m, double fps) {
        return "| " + name + " | " + pct(m.mota()) + " | " + pct(m.idf1()) + " | " + pct(m.hota()) + " | " + pct(m.motp())
                + " | " + m.idsw() + " | " + m.fp() + " | " + m.fn() + " | " + pct(m.recall()) + " | " + pct(m.precision())
                + " | " + num(fps) + " |\n";
    }

    static String pct(double x) {
        return Double.isFinite(x) ? String.format(Locale.ROOT, "%.1f", 100 * x) : "–";
    }

    static String num(double x) {
        return Double.isFinite(x) ? String.format(Locale.ROOT, "%.1f", x) : "–";
    }

    static String threshold(double t) {
        return java.math.BigDecimal.valueOf(t).stripTrailingZeros().toPlainString();
    }

    static String machineLine(Map<String, Object> m) {
        String load = "";
        if (m.get("load_average_1min_at_start") != null || m.get("load_average_1min") != null) {
            load = ", load average " + m.getOrDefault("load_average_1min_at_start", "?") + " at start and "
                    + m.getOrDefault("load_average_1min", "?") + " at the end";
        }
        return m.getOrDefault("host", "this machine") + " (" + m.get("cores") + " cores, " + m.get("os") + ", Java "
                + m.get("java") + load + ")";
    }

    static Double loadAverage() {
        double l = java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        return l >= 0 ? Math.round(l * 100) / 100.0 : null;
    }

    /** {@link #machine()} with the load average measured at the start of the run. */
    public static Map<String, Object> machine(Double loadAtStart) {
        Map<String, Object> m = machine();
        m.put("load_average_1min_at_start", loadAtStart);
        return m;
    }

    public static Map<String, Object> machine() {
        Map<String, Object> m = new LinkedHashMap<>();
        String host = System.getenv("HOSTNAME");
        if (host != null) m.put("host", host);
        m.put("cores", Runtime.getRuntime().availableProcessors());
        m.put("os", System.getProperty("os.name") + " " + System.getProperty("os.version") + " " + System.getProperty("os.arch"));
        m.put("java", System.getProperty("java.version"));
        m.put("max_heap_mb", Runtime.getRuntime().maxMemory() / (1024 * 1024));
        // The machine is shared: the load says how much of it the benchmark had.
        m.put("load_average_1min", loadAverage());
        return m;
    }

    public static Map<String, Object> json(BenchReport r) {
        Map<String, Object> j = new LinkedHashMap<>();
        j.put("generated", r.generated());
        j.put("machine", r.machine());
        j.put("options", r.options());
        Map<String, Object> configs = new LinkedHashMap<>();
        for (Map.Entry<String, String> c : r.configs().entrySet()) {
            List<RunResult> runs = r.runsOf(c.getKey());
            if (runs.isEmpty()) continue;
            Map<String, Object> cj = new LinkedHashMap<>();
            cj.put("description", c.getValue());
            Map<String, Object> seqs = new LinkedHashMap<>();
            for (RunResult run : runs) seqs.put(run.sequence(), runJson(run));
            cj.put("sequences", seqs);
            MotMetrics all = overall(runs);
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("scored_sequences", runs.stream().filter(RunResult::scored).map(RunResult::sequence).toList());
            o.put("fps", finite(overallFps(runs)));
            o.put("metrics", all == null ? null : all.toJsonMap());
            cj.put("overall", o);
            configs.put(c.getKey(), cj);
        }
        j.put("configs", configs);
        List<Map<String, Object>> sweep = new ArrayList<>();
        for (SweepPoint p : r.sweep()) {
            Map<String, Object> pj = new LinkedHashMap<>();
            pj.put("method", p.method());
            pj.put("sequence", p.sequence());
            pj.put("threshold", p.threshold());
            pj.putAll(runJson(p.result()));
            sweep.add(pj);
        }
        j.put("threshold_sweep", sweep);
        j.put("threshold_notes", r.thresholdNotes());
        j.put("notes", r.notes());
        return j;
    }

    static Map<String, Object> runJson(RunResult run) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("mode", run.mode());
        m.put("settings", new TreeMap<>(run.settings()));
        m.put("frames", run.frames());
        m.put("seconds", finite(run.seconds()));
        m.put("fps", finite(run.fps()));
        m.put("results", run.resultsFile() == null ? null : shown(run.resultsFile()));
        if (run.failed()) m.put("error", run.error());
        m.put("ground_truth", run.scored() ? "public" : run.failed() ? "unknown (run failed)" : "none");
        m.put("metrics", run.scored() ? run.metrics().toJsonMap() : null);
        return m;
    }

    /** A path as the report shows it: relative to the working directory (the project), so no machine path leaks in. */
    static String shown(Path p) {
        Path abs = p.toAbsolutePath().normalize();
        Path here = Path.of("").toAbsolutePath().normalize();
        return abs.startsWith(here.getRoot()) ? here.relativize(abs).toString().replace('\\', '/') : abs.toString();
    }

    private static Double finite(double x) {
        return Double.isFinite(x) ? x : null;
    }
}

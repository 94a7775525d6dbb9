package org.visitortracker.bench;

import org.visitortracker.metrics.MotMetrics;
import org.visitortracker.metrics.MotScorer;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;

/**
 * Results of another tracker (SORT, norfair, ByteTrack, ... run elsewhere, e.g. with {@code tools/}), scored
 * beside ours by the same scorer so that "MOTA against other trackers" is one table of the benchmark report
 * (the paper's comparison). The benchmark never runs these trackers: it reads {@code <dir>/<SEQ>.txt} in the
 * MOTChallenge results format, copies it into the submission layout {@code <out>/<name>/data/} and scores it.
 */
final class ExternalResults {
    static final String MODE = "external";
    private static final Pattern NAME = Pattern.compile("[a-z0-9][a-z0-9._-]*");

    private ExternalResults() {}

    /**
     * Parses {@code bench.external}: {@code NAME=DIR,...}. Names are the report's section titles, so they
     * must not hide one of the benchmark's own configurations.
     */
    static Map<String, Path> parse(String value, List<String> reserved) {
        Map<String, Path> out = new LinkedHashMap<>();
        for (String kv : MotBenchmark.list(value)) {
            int eq = kv.indexOf('=');
            if (eq <= 0) throw new IllegalArgumentException("bench.external: '" + kv + "' is not NAME=DIR");
            String name = kv.substring(0, eq).strip();
            Path dir = Path.of(kv.substring(eq + 1).strip());
            if (!NAME.matcher(name).matches()) {
                throw new IllegalArgumentException("bench.external: name '" + name + "' must be lower case letters, digits, '.', '_' or '-'");
            }
            if (reserved.contains(name) || name.startsWith("sweep")) {
                throw new IllegalArgumentException("bench.external: name '" + name + "' is one of the benchmark's own configurations");
            }
            if (out.containsKey(name)) throw new IllegalArgumentException("bench.external: name '" + name + "' is given twice");
            if (!Files.isDirectory(dir)) throw new IllegalArgumentException("bench.external: " + name + ": " + dir + " is not a directory");
            out.put(name, dir);
        }
        return out;
    }

    /**
     * One result per sequence that has a file in {@code dir}; sequences without one are named in {@code notes}
     * (a tracker run on some sequences only is compared on those). A file the scorer refuses is a failed run.
     */
    static List<RunResult> score(String name, Path dir, List<BenchSequence> sequences, Path out, List<String> notes) {
        List<RunResult> results = new ArrayList<>();
        List<String> missing = new ArrayList<>();
        for (BenchSequence s : sequences) {
            Path file = dir.resolve(s.name() + ".txt");
            if (!Files.isRegularFile(file)) {
                missing.add(s.name());
                continue;
            }
            Path copy = out.resolve(name).resolve("data").resolve(s.name() + ".txt");
            try {
                Files.createDirectories(copy.getParent());
                Files.copy(file, copy, StandardCopyOption.REPLACE_EXISTING);
            } catch (IOException e) {
                throw new UncheckedIOException("cannot copy " + file + ": " + e.getMessage(), e);
            }
            try {
                MotMetrics m = s.hasGroundTruth() ? new MotScorer().scoreFiles(s.groundTruth(), copy) : null;
                results.add(new RunResult(name, s.name(), MODE, Map.of(), s.info().length(), Double.NaN, m, copy, null));
            } catch (RuntimeException e) {
                String msg = e.getMessage() == null ? e.toString() : e.getMessage();
                results.add(new RunResult(name, s.name(), MODE, Map.of(), 0, Double.NaN, null, copy, msg));
            }
        }
        if (!missing.isEmpty()) notes.add(name + ": no results in " + dir + " for " + String.join(", ", missing) + ".");
        return results;
    }
}

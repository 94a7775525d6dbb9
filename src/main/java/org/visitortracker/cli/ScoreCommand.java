package org.visitortracker.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.visitortracker.metrics.MotMetrics;
import org.visitortracker.metrics.MotScorer;
import org.visitortracker.mot.MotFormatException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * {@code score}: MOTChallenge scores (CLEAR MOT, identity, HOTA) of tracker output, with the MOT15 protocol of
 * {@link org.visitortracker.metrics.MotEvaluator}. Either one file pair ({@code --gt gt.txt --results res.txt})
 * or a MOT root against a results folder ({@code --mot-root DIR --results-dir DIR}, files
 * {@code <root>/<SEQ>/gt/gt.txt} and {@code <results>/<SEQ>.txt}). {@code --json} prints one JSON object: the
 * figures of {@link MotMetrics#toJsonMap()}, or for a folder one such object per sequence plus "OVERALL".
 * Exit codes: 0 scored, 2 bad usage or bad input (one line on stderr naming the file and line), 1 other failure.
 */
@Command(name = "score", mixinStandardHelpOptions = true,
        description = "Score tracker output against MOTChallenge ground truth (MOTA, IDF1, HOTA, ...).")
public class ScoreCommand implements Callable<Integer> {
    static final int EXIT_OK = 0;
    static final int EXIT_FAILURE = 1;
    static final int EXIT_BAD_INPUT = 2;

    @Spec
    CommandSpec spec;

    @Option(names = "--gt", paramLabel = "FILE", description = "Ground-truth file (MOTChallenge gt.txt).")
    Path gt;

    @Option(names = "--results", paramLabel = "FILE", description = "Tracker result file for --gt.")
    Path results;

    @Option(names = "--mot-root", paramLabel = "DIR", description = "MOT root with <SEQ>/gt/gt.txt.")
    Path motRoot;

    @Option(names = "--results-dir", paramLabel = "DIR", description = "Folder with <SEQ>.txt result files.")
    Path resultsDir;

    @Option(names = "--json", description = "Print JSON instead of a table.")
    boolean json;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        boolean fileMode = gt != null || results != null;
        boolean dirMode = motRoot != null || resultsDir != null;
        if (fileMode == dirMode || (fileMode && (gt == null || results == null))
                || (dirMode && (motRoot == null || resultsDir == null))) {
            err.println("score: give either --gt FILE --results FILE or --mot-root DIR --results-dir DIR");
            err.flush();
            return EXIT_BAD_INPUT;
        }
        try {
            MotScorer scorer = new MotScorer();
            if (fileMode) {
                MotMetrics m = scorer.scoreFiles(gt, results);
                out.println(json ? toJson(m.toJsonMap()) : table(Map.of(results.getFileName().toString(), m), null));
            } else {
                MotScorer.RootScore rs = scorer.scoreRoot(motRoot, resultsDir);
                for (String s : rs.skipped()) err.println("score: skipped " + s + ": no " + motRoot.resolve(s).resolve("gt").resolve("gt.txt"));
                if (rs.sequences().isEmpty()) {
                    err.println("score: no result file in " + resultsDir + " matches a sequence with gt under " + motRoot);
                    err.flush();
                    return EXIT_BAD_INPUT;
                }
                if (json) {
                    Map<String, Object> all = new LinkedHashMap<>();
                    rs.sequences().forEach((k, v) -> all.put(k, v.toJsonMap()));
                    all.put("OVERALL", rs.overall().toJsonMap());
                    out.println(toJson(all));
                } else {
                    out.print(table(rs.sequences(), rs.overall()));
                }
            }
            out.flush();
            err.flush();
            return EXIT_OK;
        } catch (MotFormatException e) {
            err.println("score: " + e.getMessage());
        } catch (UncheckedIOException e) {
            if (e.getCause() instanceof NoSuchFileException nf) {
                err.println("score: no such file: " + nf.getFile());
            } else {
                err.println("score: " + e.getMessage());
                err.flush();
                return EXIT_FAILURE;
            }
        } catch (RuntimeException e) {
            err.println("score: " + e.getClass().getSimpleName() + ": " + e.getMessage());
            err.flush();
            return EXIT_FAILURE;
        }
        err.flush();
        return EXIT_BAD_INPUT;
    }

    private static String toJson(Object o) {
        try {
            return new ObjectMapper().writerWithDefaultPrettyPrinter().writeValueAsString(o);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    private static final String[] COLS = {"MOTA", "MOTP", "IDF1", "IDP", "IDR", "HOTA", "DetA", "AssA", "LocA",
            "Rcll", "Prcn", "TP", "FP", "FN", "IDSW", "Frag", "MT", "PT", "ML"};

    static String table(Map<String, MotMetrics> rows, MotMetrics overall) {
        Map<String, MotMetrics> all = new LinkedHashMap<>(rows);
        if (overall != null) all.put("OVERALL", overall);
        int w = Math.max(8, all.keySet().stream().mapToInt(String::length).max().orElse(8));
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "%-" + w + "s", "Sequence"));
        for (String c : COLS) sb.append(String.format(Locale.ROOT, " %7s", c));
        sb.append('\n');
        for (Map.Entry<String, MotMetrics> e : all.entrySet()) {
            MotMetrics m = e.getValue();
            sb.append(String.format(Locale.ROOT, "%-" + w + "s", e.getKey()));
            for (double r : new double[]{m.mota(), m.motp(), m.idf1(), m.idp(), m.idr(), m.hota(), m.detA(),
                    m.assAMean(), m.locAMean(), m.recall(), m.precision()}) {
                sb.append(Double.isFinite(r) ? String.format(Locale.ROOT, " %6.1f%%", 100 * r) : String.format(Locale.ROOT, " %7s", "-"));
            }
            for (long c : new long[]{m.tp(), m.fp(), m.fn(), m.idsw(), m.frag(), m.mt(), m.pt(), m.ml()}) {
                sb.append(String.format(Locale.ROOT, " %7d", c));
            }
            sb.append('\n');
        }
        return sb.toString();
    }
}

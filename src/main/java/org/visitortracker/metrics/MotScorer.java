package org.visitortracker.metrics;

import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotFormatException;
import org.visitortracker.mot.MotRow;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Scores MOTChallenge text files: one gt file against one result file, or a whole MOT root
 * ({@code <root>/<SEQ>/gt/gt.txt}) against a results folder ({@code <results>/<SEQ>.txt}), as py-motmetrics'
 * {@code eval_motchallenge} app lays them out. Which sequences are scored is decided by the result files, as
 * there: a result file whose sequence has no gt is skipped (listed in {@link RootScore#skipped()}); a gt
 * sequence without a result file is not scored (listed in {@link RootScore#missingResults()}). The overall row
 * is {@link MotMetrics#combine} over the scored sequences.
 */
public final class MotScorer {
    private final MotEvaluator evaluator = new MotEvaluator();

    /** Per-sequence scores (sorted by name), the overall row, and what was not scored. */
    public record RootScore(Map<String, MotMetrics> sequences, MotMetrics overall, List<String> skipped,
                            List<String> missingResults) {
        public RootScore {
            sequences = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(sequences));
            skipped = List.copyOf(skipped);
            missingResults = List.copyOf(missingResults);
        }
    }

    /**
     * Scores one result file against one gt file.
     *
     * @throws MotFormatException for a malformed line or a duplicate id in a frame (naming file and line)
     * @throws UncheckedIOException when a file cannot be read; its cause is a {@link NoSuchFileException} when
     *                              the file does not exist
     */
    public MotMetrics scoreFiles(Path gtFile, Path resultFile) {
        List<MotRow> gt = read(gtFile);
        List<MotRow> res = read(resultFile);
        try {
            return evaluator.evaluate(gt, res);
        } catch (DuplicateIdException e) {
            Path file = e.groundTruth() ? gtFile : resultFile;
            throw new MotFormatException(file, lineOfRow(file, e.secondIndex()), "id " + e.id() + " appears twice in frame "
                    + e.frame() + " (first at line " + lineOfRow(file, e.firstIndex()) + "); ids must be unique per frame");
        }
    }

    public RootScore scoreRoot(Path motRoot, Path resultsDir) {
        if (!Files.isDirectory(motRoot)) throw new UncheckedIOException(new NoSuchFileException(motRoot + " (MOT root folder)"));
        if (!Files.isDirectory(resultsDir)) throw new UncheckedIOException(new NoSuchFileException(resultsDir + " (results folder)"));
        TreeMap<String, Path> results = new TreeMap<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(resultsDir, "*.txt")) {
            for (Path p : ds) {
                if (Files.isRegularFile(p)) {
                    String name = p.getFileName().toString();
                    results.put(name.substring(0, name.length() - 4), p);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + resultsDir + ": " + e.getMessage(), e);
        }
        Map<String, MotMetrics> seqs = new LinkedHashMap<>();
        List<String> skipped = new ArrayList<>();
        for (Map.Entry<String, Path> e : results.entrySet()) {
            Path gt = motRoot.resolve(e.getKey()).resolve("gt").resolve("gt.txt");
            if (!Files.isRegularFile(gt)) {
                skipped.add(e.getKey());
                continue;
            }
            seqs.put(e.getKey(), scoreFiles(gt, e.getValue()));
        }
        List<String> missing = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(motRoot)) {
            for (Path d : ds) {
                String name = d.getFileName().toString();
                if (Files.isRegularFile(d.resolve("gt").resolve("gt.txt")) && !results.containsKey(name)) missing.add(name);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + motRoot + ": " + e.getMessage(), e);
        }
        missing.sort(null);
        return new RootScore(seqs, MotMetrics.combine(new ArrayList<>(seqs.values())), skipped, missing);
    }

    private static List<MotRow> read(Path file) {
        if (!Files.isRegularFile(file)) throw new UncheckedIOException(new NoSuchFileException(file.toString()));
        return MotFile.read(file);
    }

    /** 1-based line of the k-th row MotFile.read returned (it skips blank lines). */
    static int lineOfRow(Path file, int rowIndex) {
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String line;
            int lineNo = 0, row = -1;
            while ((line = in.readLine()) != null) {
                lineNo++;
                if (!line.strip().isEmpty() && ++row == rowIndex) return lineNo;
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        return -1;
    }
}

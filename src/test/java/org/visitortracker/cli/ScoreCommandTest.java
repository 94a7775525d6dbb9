package org.visitortracker.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.visitortracker.metrics.MotMetrics;
import org.visitortracker.testing.SyntheticSequences;
import picocli.CommandLine;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

class ScoreCommandTest {
    @TempDir
    Path tmp;

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cl = new CommandLine(new ScoreCommand());
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        return cl.execute(args);
    }

    private Path edge(String sub) throws Exception {
        return Path.of(getClass().getResource("/parity/edge/expected.json").toURI()).getParent().resolve(sub);
    }

    /** The edge-case sequences as a MOT root in the temporary folder. */
    private Path edgeRoot() throws Exception {
        return SyntheticSequences.motRoot(edge("sequences"), tmp.resolve("edge-root"));
    }

    @Test
    void jsonForOneFilePairHasExactlyTheDocumentedKeys() throws Exception {
        int rc = run("--gt", edge("sequences/FramesOutsideGt.gt.txt").toString(),
                "--results", edge("results/FramesOutsideGt.txt").toString(), "--json");
        assertEquals(0, rc, err.toString());
        JsonNode j = new ObjectMapper().readTree(out.toString());
        List<String> keys = new ArrayList<>();
        j.fieldNames().forEachRemaining(keys::add);
        assertEquals(MotMetrics.JSON_KEYS, keys);
        assertEquals(1.0 / 3, j.get("MOTA").asDouble(), 1e-9); // py-motmetrics: 0.33333333333333337
        assertTrue(j.get("FP").isIntegralNumber());
        assertEquals(2, j.get("FP").asInt());
        assertEquals("", err.toString());
    }

    @Test
    void jsonForAFolderHasOneObjectPerSequenceAndOverall() throws Exception {
        int rc = run("--mot-root", edgeRoot().toString(), "--results-dir", edge("results").toString(), "--json");
        assertEquals(0, rc, err.toString());
        JsonNode j = new ObjectMapper().readTree(out.toString());
        List<String> keys = new ArrayList<>();
        j.fieldNames().forEachRemaining(keys::add);
        assertEquals(List.of("EmptyGt", "EmptyResults", "FramesOutsideGt", "OVERALL"), keys);
        assertTrue(j.get("EmptyGt").get("MOTA").isNull());
        assertEquals(-0.41666666666666674, j.get("OVERALL").get("MOTA").asDouble(), 1e-9);
    }

    @Test
    void tableWithoutJson() throws Exception {
        int rc = run("--mot-root", edgeRoot().toString(), "--results-dir", edge("results").toString());
        assertEquals(0, rc, err.toString());
        String[] lines = out.toString().split("\n");
        assertEquals(5, lines.length);
        assertTrue(lines[0].startsWith("Sequence") && lines[0].contains("MOTA") && lines[0].contains("HOTA"));
        assertTrue(lines[4].startsWith("OVERALL"));
        assertTrue(lines[3].contains("33.3%"), lines[3]);
    }

    @Test
    void badUsageExitsTwoWithOneLine() {
        assertEquals(2, run("--gt", "a.txt"));
        assertEquals(1, err.toString().strip().lines().count());
        assertTrue(err.toString().contains("--mot-root"));
    }

    @Test
    void mixingModesIsBadUsage() {
        assertEquals(2, run("--gt", "a", "--results", "b", "--mot-root", "c", "--results-dir", "d"));
    }

    @Test
    void unknownOptionIsBadUsage() {
        assertEquals(2, run("--frobnicate"));
    }

    @Test
    void malformedFileExitsTwoNamingFileAndLineWithoutStackTrace() throws IOException {
        Path gt = tmp.resolve("gt.txt");
        Path res = tmp.resolve("res.txt");
        Files.writeString(gt, "1,1,10,10,20,40,1,-1,-1,-1\n");
        Files.writeString(res, "1,5,10,10,20,40,1,-1,-1,-1\n1,6,10\n");
        assertEquals(2, run("--gt", gt.toString(), "--results", res.toString()));
        String e = err.toString().strip();
        assertEquals(1, e.lines().count(), e);
        assertTrue(e.contains(res + ":2:"), e);
        assertFalse(e.contains("\tat "), e);
    }

    @Test
    void missingFileExitsTwo() throws IOException {
        Path gt = tmp.resolve("gt.txt");
        Files.writeString(gt, "1,1,10,10,20,40,1,-1,-1,-1\n");
        assertEquals(2, run("--gt", gt.toString(), "--results", tmp.resolve("nope.txt").toString()));
        assertTrue(err.toString().contains("nope.txt"), err.toString());
    }

    @Test
    void folderWithoutAnyMatchingSequenceExitsTwo() throws IOException {
        Path root = Files.createDirectories(tmp.resolve("root"));
        Path res = Files.createDirectories(tmp.resolve("res"));
        Files.writeString(res.resolve("X.txt"), "1,5,10,10,20,40,1,-1,-1,-1\n");
        assertEquals(2, run("--mot-root", root.toString(), "--results-dir", res.toString()));
        assertTrue(err.toString().contains("skipped X"), err.toString());
    }
}

package org.visitortracker.metrics;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.mot.MotFormatException;
import org.visitortracker.mot.MotRow;
import org.visitortracker.testing.SyntheticSequences;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Edge cases, scored as the reference tools score them. The synthetic sequences under
 * {@code parity/edge/root} (our own, 6 frames) were run through py-motmetrics 1.4.0 and TrackEval by
 * {@code tools/parity_expected.py}; see {@code parity/edge/COMMANDS.md}.
 */
class MotEdgeCaseTest {
    @TempDir
    Path tmp;

    private static Path edgeDir() throws Exception {
        return Path.of(MotEdgeCaseTest.class.getResource("/parity/edge/expected.json").toURI()).getParent();
    }

    private MotScorer.RootScore edgeScore() throws Exception {
        return new MotScorer().scoreRoot(SyntheticSequences.motRoot(edgeDir().resolve("sequences"), tmp.resolve("edge-root")),
                edgeDir().resolve("results"));
    }

    private static JsonNode expected(String seq) throws Exception {
        return MotParityTest.readExpected(edgeDir().resolve("expected.json")).get("results").get(seq);
    }

    /**
     * Result boxes in frames where the gt has no box (frame 6, past the last gt frame) are false positives and
     * the frame counts, as py-motmetrics does; TrackEval agrees for frames within seqLength (it refuses frames
     * beyond seqLength, which we do not check). Frame 4 holds one conf-0 gt box, ignored.
     */
    @Test
    void resultsInFramesOutsideTheGt() throws Exception {
        MotMetrics m = edgeScore().sequences().get("FramesOutsideGt");
        MotParityTest.compare("FramesOutsideGt", expected("FramesOutsideGt"), m);
        assertEquals(5, m.numFrames());
        assertEquals(2, m.fp());
    }

    /** Empty result file: every gt box is a miss; MOTA 0, IDF1 0, HOTA 0, MOTP undefined (JSON null). */
    @Test
    void emptyResultsFile() throws Exception {
        MotMetrics m = edgeScore().sequences().get("EmptyResults");
        MotParityTest.compare("EmptyResults", expected("EmptyResults"), m);
        Map<String, Object> j = m.toJsonMap();
        assertEquals(0.0, j.get("MOTA"));
        assertEquals(6L, j.get("FN"));
        assertEquals(0.0, j.get("HOTA"));
        assertNull(j.get("MOTP"));
        assertNull(j.get("Precision"));
    }

    /** Empty gt: every result box is a false positive; MOTA is −∞ in py-motmetrics, written as JSON null. */
    @Test
    void emptyGroundTruth() throws Exception {
        MotMetrics m = edgeScore().sequences().get("EmptyGt");
        MotParityTest.compare("EmptyGt", expected("EmptyGt"), m);
        assertEquals(Double.NEGATIVE_INFINITY, m.mota());
        assertNull(m.toJsonMap().get("MOTA"));
        assertNull(m.toJsonMap().get("Recall"));
        assertEquals(7L, m.toJsonMap().get("FP"));
    }

    /**
     * Overall row: everything as py-motmetrics / TrackEval, except MOTP. py-motmetrics' overall MOTP is
     * Σ motp_i · matches_i / Σ matches_i, which is NaN here because the empty sequences' motp_i is NaN
     * (NaN · 0); we sum the distances instead, which gives the same weighted mean over sequences with matches.
     */
    @Test
    void overallOfTheEdgeSequences() throws Exception {
        JsonNode overall = expected("OVERALL");
        MotMetrics m = edgeScore().overall();
        MotParityTest.compare("edge/OVERALL", overall, m, false);
        assertTrue(Double.isNaN(overall.get("motmetrics").get("motp").asDouble()), "py-motmetrics quirk");
        double only = expected("FramesOutsideGt").get("motmetrics").get("motp").asDouble();
        assertEquals(only, m.motpDistance(), 1e-12);
        assertEquals(1 - only, m.motp(), 1e-12);
    }

    /** TrackEval refuses an id twice in a frame; so do we, naming the file and the line of the second row. */
    @Test
    void duplicateIdInOneFrameIsRefusedWithFileAndLine() throws IOException {
        Path gt = tmp.resolve("gt.txt");
        Path res = tmp.resolve("res.txt");
        Files.writeString(gt, "1,1,10,10,20,40,1,-1,-1,-1\n2,1,10,10,20,40,1,-1,-1,-1\n");
        Files.writeString(res, "1,5,10,10,20,40,1,-1,-1,-1\n\n2,5,10,10,20,40,1,-1,-1,-1\n2,5,50,50,20,40,1,-1,-1,-1\n");
        MotFormatException e = assertThrows(MotFormatException.class, () -> new MotScorer().scoreFiles(gt, res));
        assertEquals(res, e.file());
        assertEquals(4, e.line());
        assertTrue(e.getMessage().contains("first at line 3"), e.getMessage());

        Files.writeString(gt, "1,1,10,10,20,40,1,-1,-1,-1\n1,1,10,10,20,40,0,-1,-1,-1\n");
        Files.writeString(res, "1,5,10,10,20,40,1,-1,-1,-1\n");
        MotFormatException g = assertThrows(MotFormatException.class, () -> new MotScorer().scoreFiles(gt, res));
        assertEquals(gt, g.file());
        assertEquals(2, g.line());
    }

    @Test
    void duplicateIdInRowsIsRefusedByTheEvaluator() {
        MotRow a = new MotRow(3, 7, new BoundingBox(0, 0, 10, 10), 1, -1, -1, -1);
        MotRow b = new MotRow(3, 7, new BoundingBox(5, 5, 10, 10), 1, -1, -1, -1);
        DuplicateIdException e = assertThrows(DuplicateIdException.class,
                () -> new MotEvaluator().evaluate(List.of(), List.of(a, b)));
        assertEquals(3, e.frame());
        assertEquals(7, e.id());
        assertEquals(1, e.secondIndex());
    }

    @Test
    void malformedLineNamesFileAndLine() throws IOException {
        Path gt = tmp.resolve("gt.txt");
        Path res = tmp.resolve("res.txt");
        Files.writeString(gt, "1,1,10,10,20,40,1,-1,-1,-1\n");
        Files.writeString(res, "1,5,10,10,20,40,1,-1,-1,-1\n2,5,10,ten,20,40,1,-1,-1,-1\n");
        MotFormatException e = assertThrows(MotFormatException.class, () -> new MotScorer().scoreFiles(gt, res));
        assertEquals(2, e.line());
        assertTrue(e.getMessage().startsWith(res + ":2:"), e.getMessage());
    }

    /** A gt sequence without a result file is not scored; a result file without gt is skipped. */
    @Test
    void rootListsSkippedAndMissingSequences() throws IOException {
        Path root = tmp.resolve("root");
        Path results = tmp.resolve("results");
        Files.createDirectories(root.resolve("A/gt"));
        Files.createDirectories(root.resolve("B/gt"));
        Files.createDirectories(results);
        Files.writeString(root.resolve("A/gt/gt.txt"), "1,1,10,10,20,40,1,-1,-1,-1\n");
        Files.writeString(root.resolve("B/gt/gt.txt"), "1,1,10,10,20,40,1,-1,-1,-1\n");
        Files.writeString(results.resolve("A.txt"), "1,3,10,10,20,40,1,-1,-1,-1\n");
        Files.writeString(results.resolve("C.txt"), "1,3,10,10,20,40,1,-1,-1,-1\n");
        MotScorer.RootScore s = new MotScorer().scoreRoot(root, results);
        assertEquals(List.of("A"), List.copyOf(s.sequences().keySet()));
        assertEquals(List.of("C"), s.skipped());
        assertEquals(List.of("B"), s.missingResults());
        assertEquals(1.0, s.overall().mota());
        assertEquals(1.0, s.overall().motp(), 1e-12);
    }
}

package org.visitortracker.metrics;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.visitortracker.testing.SyntheticSequences;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The matching rules one by one, on small synthetic sequences of our own (parity/rules, see COMMANDS.md there),
 * against py-motmetrics 1.4.0 and TrackEval: carrying last frame's match forward before the optimal assignment
 * (CarryForward), fragmentation and the MT/PT/ML thresholds at exactly 80 % and 20 % (FragAndCoverage), a frame
 * holding only a conf-0 gt row and zero-area boxes (IgnoredAndZeroArea), identical boxes under different ids
 * (TieBreak, where the assignment has exact ties).
 *
 * <p>On TieBreak py-motmetrics' answer depends on its LAP solver: with SciPy (its required dependency) it agrees
 * with us; with the optional lap package, which it prefers when installed, it breaks the tie in frame 1 the
 * other way and counts one switch fewer. We follow SciPy, as TrackEval does.
 */
class MotRulesParityTest {
    @TempDir
    Path tmp;

    @TestFactory
    List<DynamicTest> rules() throws Exception {
        Path dir = Path.of(getClass().getResource("/parity/rules/expected.json").toURI()).getParent();
        JsonNode doc = MotParityTest.readExpected(dir.resolve("expected.json"));
        MotScorer.RootScore score = new MotScorer().scoreRoot(SyntheticSequences.motRoot(dir.resolve("sequences"), tmp), dir.resolve("results"));
        List<DynamicTest> tests = new ArrayList<>();
        for (JsonNode s : doc.get("sequences")) {
            String seq = s.asText();
            tests.add(DynamicTest.dynamicTest(seq,
                    () -> MotParityTest.compare("rules/" + seq, doc.get("results").get(seq), score.sequences().get(seq))));
        }
        tests.add(DynamicTest.dynamicTest("TieBreak: lap breaks the tie the other way", () -> {
            JsonNode lap = doc.get("results").get("TieBreak").get("motmetrics_lap");
            org.junit.jupiter.api.Assumptions.assumeTrue(lap != null, "expected.json made without lap");
            MotMetrics m = score.sequences().get("TieBreak");
            org.junit.jupiter.api.Assertions.assertEquals(m.idsw() - 1, lap.get("num_switches").asLong());
            org.junit.jupiter.api.Assertions.assertEquals(m.idf1(), lap.get("idf1").asDouble(), 1e-12);
        }));
        tests.add(DynamicTest.dynamicTest("OVERALL",
                () -> MotParityTest.compare("rules/OVERALL", doc.get("results").get("OVERALL"), score.overall())));
        return tests;
    }
}

package org.visitortracker.metrics;

import com.fasterxml.jackson.core.json.JsonReadFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * Parity with py-motmetrics 1.4.0 (CLEAR MOT, identity) and TrackEval (HOTA) on tracker output nobody here
 * wrote: py-motmetrics' own TUD-Campus / TUD-Stadtmitte fixtures and SORT on five MOT15 sequences. Expected
 * values were produced by {@code tools/parity_expected.py} (see COMMANDS.md beside the fixtures).
 */
class MotParityTest {
    private static final double TOL = 1e-6;

    @TestFactory
    List<DynamicTest> motmetricsFixtures() throws Exception {
        return fixtures("motmetrics");
    }

    @TestFactory
    List<DynamicTest> sortFixtures() throws Exception {
        return fixtures("sort");
    }

    private List<DynamicTest> fixtures(String group) throws IOException, URISyntaxException {
        String root = System.getProperty("mot.root");
        assumeTrue(root != null && Files.isDirectory(Path.of(root)), "MOT15 data (mot.root) not available");
        Path dir = Path.of(getClass().getResource("/parity/" + group + "/expected.json").toURI()).getParent();
        JsonNode doc = readExpected(dir.resolve("expected.json"));
        MotScorer.RootScore score = new MotScorer().scoreRoot(Path.of(root), dir);
        List<DynamicTest> tests = new ArrayList<>();
        for (JsonNode s : doc.get("sequences")) {
            String seq = s.asText();
            tests.add(DynamicTest.dynamicTest(group + "/" + seq,
                    () -> compare(group + "/" + seq, doc.get("results").get(seq), score.sequences().get(seq))));
            // on real tracker output there are no exact ties: py-motmetrics gives the same with lap as with SciPy
            if (doc.get("results").get(seq).has("motmetrics_lap")) {
                tests.add(DynamicTest.dynamicTest(group + "/" + seq + " (py-motmetrics with lap)",
                        () -> compare(group + "/" + seq, doc.get("results").get(seq), score.sequences().get(seq),
                                true, "motmetrics_lap")));
            }
        }
        tests.add(DynamicTest.dynamicTest(group + "/OVERALL", () -> {
            assertEquals(doc.get("sequences").size(), score.sequences().size(), "sequences scored");
            compare(group + "/OVERALL", doc.get("results").get("OVERALL"), score.overall());
        }));
        return tests;
    }

    /** Python's json writes NaN and -Infinity for py-motmetrics' undefined ratios. */
    static JsonNode readExpected(Path file) throws IOException {
        ObjectMapper om = JsonMapper.builder().enable(JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS).build();
        return om.readTree(file.toFile());
    }

    static void compare(String what, JsonNode expected, MotMetrics m) {
        compare(what, expected, m, true);
    }

    /** @param checkMotp false where py-motmetrics' overall MOTP is NaN because a sequence had no match */
    static void compare(String what, JsonNode expected, MotMetrics m, boolean checkMotp) {
        compare(what, expected, m, checkMotp, "motmetrics");
    }

    /**
     * @param mmKey "motmetrics" (py-motmetrics with SciPy, its required solver) or "motmetrics_lap" (with the
     *              optional lap solver, which it prefers when installed)
     */
    static void compare(String what, JsonNode expected, MotMetrics m, boolean checkMotp, String mmKey) {
        JsonNode mm = expected.get(mmKey);
        assertTrue(mm != null, what + ": no " + mmKey + " block in expected.json");
        count(what, mm, "num_frames", m.numFrames());
        count(what, mm, "num_objects", m.numObjects());
        count(what, mm, "num_predictions", m.numPredictions());
        count(what, mm, "num_unique_objects", m.numUniqueObjects());
        count(what, mm, "num_detections", m.tp());
        count(what, mm, "num_false_positives", m.fp());
        count(what, mm, "num_misses", m.fn());
        count(what, mm, "num_switches", m.idsw());
        count(what, mm, "num_fragmentations", m.frag());
        count(what, mm, "mostly_tracked", m.mt());
        count(what, mm, "partially_tracked", m.pt());
        count(what, mm, "mostly_lost", m.ml());
        count(what, mm, "idtp", m.idtp());
        count(what, mm, "idfp", m.idfp());
        count(what, mm, "idfn", m.idfn());
        ratio(what, mm, "mota", m.mota());
        if (checkMotp) {
            ratio(what, mm, "motp", m.motpDistance());
            assertEquals(1 - mm.get("motp").asDouble(), m.motp(), TOL, what + " MOTP = 1 - motp_mm");
        }
        ratio(what, mm, "precision", m.precision());
        ratio(what, mm, "recall", m.recall());
        ratio(what, mm, "idf1", m.idf1());
        ratio(what, mm, "idp", m.idp());
        ratio(what, mm, "idr", m.idr());

        JsonNode te = expected.get("trackeval_hota");
        assertEquals(te.get("HOTA").asDouble(), m.hota(), TOL, what + " HOTA");
        assertEquals(te.get("DetA").asDouble(), m.detA(), TOL, what + " DetA");
        assertEquals(te.get("AssA").asDouble(), m.assAMean(), TOL, what + " AssA");
        assertEquals(te.get("LocA").asDouble(), m.locAMean(), TOL, what + " LocA");
        for (int a = 0; a < MotMetrics.ALPHAS.length; a++) {
            assertEquals(te.get("alphas").get(a).asDouble(), MotMetrics.ALPHAS[a], 0.0, "alpha " + a);
            String at = what + " alpha " + MotMetrics.ALPHAS[a];
            assertEquals(te.get("HOTA_TP").get(a).asLong(), m.hotaTp()[a], at + " HOTA_TP");
            assertEquals(te.get("HOTA_FN").get(a).asLong(), m.hotaFn()[a], at + " HOTA_FN");
            assertEquals(te.get("HOTA_FP").get(a).asLong(), m.hotaFp()[a], at + " HOTA_FP");
            assertEquals(te.get("AssA_per_alpha").get(a).asDouble(), m.assA()[a], TOL, at + " AssA");
            assertEquals(te.get("LocA_per_alpha").get(a).asDouble(), m.locA()[a], TOL, at + " LocA");
            assertEquals(te.get("HOTA_per_alpha").get(a).asDouble(), m.hotaPerAlpha()[a], TOL, at + " HOTA");
        }
    }

    private static void count(String what, JsonNode mm, String key, long actual) {
        double e = mm.get(key).asDouble();
        assertEquals(e, Math.rint(e), 0.0, key + " is a whole number");
        assertEquals((long) e, actual, what + " " + key);
    }

    private static void ratio(String what, JsonNode mm, String key, double actual) {
        assertEquals(mm.get(key).asDouble(), actual, TOL, what + " " + key);
    }
}

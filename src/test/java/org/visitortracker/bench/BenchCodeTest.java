package org.visitortracker.bench;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;
import org.visitortracker.metrics.MotEvaluator;
import org.visitortracker.metrics.MotMetrics;
import org.visitortracker.metrics.MotScorer;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotRow;
import org.visitortracker.mot.SeqInfo;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The benchmark's own code: the synthetic scene, sequence discovery and the report writer. No tracker runs. */
class BenchCodeTest {

    @Test
    void syntheticSceneIsDeterministicAndKeepsEveryObjectInside() {
        SyntheticScene a = SyntheticScene.generate(50, 40, 7), b = SyntheticScene.generate(50, 40, 7);
        assertEquals(a.detLines(), b.detLines());
        assertEquals(a.gtLines(), b.gtLines());
        assertNotEquals(a.detLines(), SyntheticScene.generate(50, 40, 8).detLines());
        assertEquals(50 * 40, a.detLines().size());
        for (int f = 1; f <= a.frames(); f++) {
            for (int id = 1; id <= a.objects(); id++) {
                BoundingBox t = a.truth(f, id);
                assertTrue(t.x() >= 0 && t.y() >= 0 && t.right() <= a.width() && t.bottom() <= a.height(), "inside at frame " + f);
                BoundingBox d = a.detection(f, id);
                assertTrue(Math.abs(d.x() - t.x()) < 6 * SyntheticScene.NOISE_PX, "noise is small");
            }
        }
    }

    @Test
    void syntheticObjectsMoveAtConstantVelocityBetweenBounces() {
        SyntheticScene s = SyntheticScene.generate(10, 30, 3);
        for (int id = 1; id <= s.objects(); id++) {
            for (int f = 2; f < s.frames(); f++) {
                double dx1 = s.truth(f, id).x() - s.truth(f - 1, id).x(), dx2 = s.truth(f + 1, id).x() - s.truth(f, id).x();
                double dy1 = s.truth(f, id).y() - s.truth(f - 1, id).y(), dy2 = s.truth(f + 1, id).y() - s.truth(f, id).y();
                // A bounce clamps the box to the border: steps next to a border contact are not constant.
                boolean bounce = touches(s, s.truth(f - 1, id)) || touches(s, s.truth(f, id)) || touches(s, s.truth(f + 1, id));
                if (!bounce) {
                    assertEquals(dx1, dx2, 1e-9);
                    assertEquals(dy1, dy2, 1e-9);
                }
            }
        }
    }

    private static boolean touches(SyntheticScene s, BoundingBox b) {
        return b.x() <= 1e-9 || b.y() <= 1e-9 || b.right() >= s.width() - 1e-9 || b.bottom() >= s.height() - 1e-9;
    }

    @Test
    void syntheticSceneWritesAMotChallengeSequence(@TempDir Path dir) {
        SyntheticScene s = SyntheticScene.generate(20, 15, 42);
        s.write(dir);
        SeqInfo info = SeqInfo.read(dir.resolve("seqinfo.ini"));
        assertEquals(15, info.length());
        assertEquals(s.width(), info.width());
        TreeMap<Integer, List<Detection>> dets = MotFile.readDetections(dir.resolve("det/det.txt"), 0);
        assertEquals(15, dets.size());
        dets.values().forEach(l -> assertEquals(20, l.size()));
        // gt scored against itself is perfect: the files are what MotScorer reads.
        MotMetrics m = new MotScorer().scoreFiles(dir.resolve("gt/gt.txt"), dir.resolve("gt/gt.txt"));
        assertEquals(1.0, m.mota(), 1e-12);
        assertEquals(1.0, m.idf1(), 1e-12);
    }

    @Test
    void discoversSequencesAndWhatEachHas(@TempDir Path root) throws IOException {
        SyntheticScene.generate(3, 5, 1).write(root.resolve("A"));
        SyntheticScene.generate(3, 5, 1).write(root.resolve("B"));
        Files.delete(root.resolve("B/gt/gt.txt"));
        Files.createDirectories(root.resolve("B/img1"));
        Files.write(root.resolve("B/img1/000001.jpg"), new byte[] {1});
        Files.createDirectories(root.resolve("not-a-sequence"));

        List<BenchSequence> all = BenchSequence.discover(root, List.of(), Map.of());
        assertEquals(List.of("A", "B"), all.stream().map(BenchSequence::name).toList());
        assertTrue(all.get(0).hasGroundTruth() && all.get(0).hasDetections() && !all.get(0).hasFrames());
        assertFalse(all.get(1).hasGroundTruth());
        assertEquals(root.resolve("B/img1").toString(), all.get(1).frames());

        Path video = root.resolve("stand-in.avi");
        Files.write(video, new byte[] {1});
        BenchSequence a = BenchSequence.discover(root, List.of("A"), Map.of("A", video.toString())).get(0);
        assertEquals(video.toString(), a.frames());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> BenchSequence.discover(root, List.of("C"), Map.of()));
        assertTrue(e.getMessage().contains("A, B"), e.getMessage());
    }

    private static List<MotRow> rows(int frames, int... idsPerFrame) {
        List<MotRow> l = new ArrayList<>();
        for (int f = 1; f <= frames; f++) {
            for (int id : idsPerFrame) l.add(new MotRow(f, id, new BoundingBox(100 * id + f, 50, 40, 100), 1, -1, -1, -1));
        }
        return l;
    }

    private static BenchReport report(Path dir) {
        MotEvaluator ev = new MotEvaluator();
        MotMetrics perfect = ev.evaluate(rows(10, 1, 2), rows(10, 1, 2));
        MotMetrics half = ev.evaluate(rows(10, 1, 2), rows(10, 1));
        Map<String, String> cfg = Map.of("tracker.method", "paper");
        List<RunResult> runs = List.of(
                new RunResult("paper-video", "S1", "video", cfg, 10, 2.0, perfect, dir.resolve("S1.txt"), null),
                new RunResult("paper-video", "S2", "video", cfg, 10, 0.5, half, dir.resolve("S2.txt"), null),
                new RunResult("paper-video", "S3", "video", cfg, 30, 1.5, null, dir.resolve("S3.txt"), null),
                new RunResult("paper-video", "S4", "video", cfg, 0, Double.NaN, null, dir.resolve("S4.txt"), "boom | bang"));
        List<SweepPoint> sweep = List.of(new SweepPoint("paper", "S1", 0.7, runs.get(1)), new SweepPoint("paper", "S1", 0.9, runs.get(0)));
        return new BenchReport("2026-01-01 00:00 UTC", Map.of("cores", 2, "os", "Linux", "java", "17"), Map.of("mot.root", "r"),
                new java.util.LinkedHashMap<>(Map.of("paper-video", "the paper's pipeline")), runs, sweep,
                Map.of("paper", "a note on the sweep"), List.of("a free note"));
    }

    @Test
    void reportHasARowPerSequenceAnOverallRowAndSaysWhatIsNotScored(@TempDir Path dir) throws IOException {
        BenchReport r = report(dir);
        String md = ReportWriter.markdown(r);
        assertTrue(md.contains("| S1 | 100.0 | 100.0 | 100.0 | 100.0 | 0 | 0 | 0 | 100.0 | 100.0 | 5.0 |"), md);
        assertTrue(md.contains("| S2 | 50.0 |"), md);
        assertTrue(md.contains("| S3 | no public ground truth | | | | | | | | | 20.0 |"), md);
        assertTrue(md.contains("| S4 | failed: boom / bang |"), md);
        // OVERALL: 40 gt boxes, 30 matched -> MOTA 75 %; fps over the three runs that ran: 50 frames / 4 s.
        assertTrue(md.contains("| **OVERALL** (2 scored) | 75.0 |"), md);
        assertTrue(md.contains("| 12.5 |\n"), md);
        assertTrue(md.contains("| 0.7 | 50.0 | 66.7 |"), md);
        assertTrue(md.contains("| 0.9 | 100.0 | 100.0 |"), md);
        assertTrue(md.contains("No public ground truth (MOTChallenge holds it back): S3."), md);
        assertTrue(md.contains("a note on the sweep") && md.contains("a free note"), md);

        Map<String, Object> j = ReportWriter.json(r);
        @SuppressWarnings("unchecked")
        Map<String, Object> c = (Map<String, Object>) ((Map<String, Object>) j.get("configs")).get("paper-video");
        @SuppressWarnings("unchecked")
        Map<String, Object> overall = (Map<String, Object>) c.get("overall");
        assertEquals(List.of("S1", "S2"), overall.get("scored_sequences"));
        @SuppressWarnings("unchecked")
        Map<String, Object> s3 = (Map<String, Object>) ((Map<String, Object>) c.get("sequences")).get("S3");
        assertEquals("none", s3.get("ground_truth"));
        assertNull(s3.get("metrics"));

        ReportWriter.write(r, dir.resolve("out"));
        assertTrue(Files.readString(dir.resolve("out/report.md")).startsWith("# MOT benchmark"));
        assertTrue(Files.readString(dir.resolve("out/summary.json")).contains("\"MOTA\" : 0.75"));
    }

    @Test
    void timingReportNamesEveryModeAndRatio(@TempDir Path dir) throws IOException {
        TimingBenchmark.Options o = new TimingBenchmark.Options(List.of(10), 21, 1, 42, 1199, dir, null, TimingBenchmark.MODES);
        List<TimingBenchmark.Measurement> m = List.of(
                new TimingBenchmark.Measurement(10, TimingBenchmark.SINGLE, 21, 0.021, 0.001, Double.NaN, 0, null, 1.0, 1.0, null,
                        List.of(), List.of(1.0)),
                new TimingBenchmark.Measurement(10, TimingBenchmark.AGENTS, 21, 0.31, 0.11, 0.5, 10, true, 1.0, 1.0, null,
                        List.of("race", "race"), List.of(10.0)));
        TimingBenchmark.write(o, "2026-01-01 00:00 UTC", Map.of("cores", 2, "os", "Linux", "java", "17"), m, dir);
        String md = Files.readString(dir.resolve("timing.md"));
        assertTrue(md.contains("| 10 | single-thread | 1.00 | 1.00 | 1 | 1.00 | – | 0 | – | 100.0 | 100.0 |"), md);
        assertTrue(md.contains("| 10 | agents | 14.76 | 10.00 | 10.00 | 110.00 | 0.50 | 10 | yes | 100.0 | 100.0 |"), md);
        assertTrue(md.contains("10 objects, agents: 2 × \"race\""), md);
        assertTrue(Files.size(dir.resolve("timing.png")) > 0);
    }

    @Test
    void externalResultsAreCopiedScoredAndNamedWhenMissing(@TempDir Path root) throws IOException {
        SyntheticScene.generate(3, 5, 1).write(root.resolve("mot/A"));
        SyntheticScene.generate(3, 5, 2).write(root.resolve("mot/B"));
        SyntheticScene.generate(3, 5, 3).write(root.resolve("mot/C"));
        Files.delete(root.resolve("mot/C/gt/gt.txt"));
        Path ext = Files.createDirectories(root.resolve("sort"));
        Files.copy(root.resolve("mot/A/gt/gt.txt"), ext.resolve("A.txt"));
        Files.writeString(ext.resolve("C.txt"), "1,1,10,10,5,5,1,-1,-1,-1\n");
        List<BenchSequence> seqs = BenchSequence.discover(root.resolve("mot"), List.of(), Map.of());
        List<String> notes = new ArrayList<>();

        List<RunResult> r = ExternalResults.score("sort", ext, seqs, root.resolve("out"), notes);

        assertEquals(List.of("A", "C"), r.stream().map(RunResult::sequence).toList());
        assertEquals(1.0, r.get(0).metrics().mota(), 1e-12);
        assertEquals(ExternalResults.MODE, r.get(0).mode());
        assertTrue(Double.isNaN(r.get(0).fps()), "an external run has no fps");
        assertTrue(Files.isRegularFile(root.resolve("out/sort/data/A.txt")), "copied into the submission layout");
        assertFalse(r.get(1).scored() || r.get(1).failed(), "C has no gt: written, not scored");
        assertEquals(List.of("sort: no results in " + ext + " for B."), notes);

        Files.writeString(ext.resolve("A.txt"), "1,1,10,10,-5,5,1,-1,-1,-1\n");
        RunResult bad = ExternalResults.score("sort", ext, seqs.subList(0, 1), root.resolve("out"), new ArrayList<>()).get(0);
        assertTrue(bad.failed() && bad.error().contains("A.txt:1"), bad.error());
    }

    @Test
    void externalOptionIsValidatedAtStart(@TempDir Path dir) {
        assertEquals(Map.of("sort", dir, "byte-track.0.6", dir),
                ExternalResults.parse("sort=" + dir + ", byte-track.0.6=" + dir, MotBenchmark.CONFIGS));
        for (String bad : List.of("sort", "=x", "Sort=" + dir, "visitor-public=" + dir, "sweep-x=" + dir,
                "a=" + dir + ",a=" + dir, "a=" + dir.resolve("missing"))) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> ExternalResults.parse(bad, MotBenchmark.CONFIGS), bad);
            assertTrue(e.getMessage().startsWith("bench.external: "), e.getMessage());
        }
    }

    @Test
    void sideBySideComparesConfigurationsOnTheSequencesAllOfThemScored(@TempDir Path dir) {
        MotEvaluator ev = new MotEvaluator();
        MotMetrics perfect = ev.evaluate(rows(10, 1, 2), rows(10, 1, 2));
        MotMetrics half = ev.evaluate(rows(10, 1, 2), rows(10, 1));
        List<RunResult> runs = List.of(
                new RunResult("visitor-public", "S1", "public", Map.of(), 10, 1.0, perfect, dir.resolve("a"), null),
                new RunResult("visitor-public", "S2", "public", Map.of(), 10, 1.0, half, dir.resolve("b"), null),
                new RunResult("sort", "S1", ExternalResults.MODE, Map.of(), 10, Double.NaN, half, dir.resolve("c"), null));
        Map<String, String> configs = new java.util.LinkedHashMap<>();
        configs.put("visitor-public", "ours");
        configs.put("sort", "SORT");
        BenchReport r = new BenchReport("2026-01-01 00:00 UTC", Map.of("cores", 2), Map.of(), configs, runs, List.of(), Map.of(), List.of());
        String md = ReportWriter.markdown(r);
        assertTrue(md.contains("## Side by side: det.txt boxes\n\nOVERALL on the 1 sequences every configuration below scored (S1)."), md);
        assertTrue(md.contains("| visitor-public | 100.0 | 100.0 |"), md);
        assertTrue(md.contains("| sort | 50.0 |"), md);
        assertFalse(md.contains("Side by side: from the frames"), "no video run, and other trackers join the det.txt family: " + md);
        assertTrue(md.contains("| **OVERALL** (1 scored) | 50.0 |"), "the external section keeps its own rows: " + md);
    }
}

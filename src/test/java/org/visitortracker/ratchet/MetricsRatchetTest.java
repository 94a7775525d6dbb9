package org.visitortracker.ratchet;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import org.junit.jupiter.api.Test;
import org.visitortracker.config.Settings;
import org.visitortracker.metrics.MotMetrics;
import org.visitortracker.metrics.MotScorer;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunContext;
import org.visitortracker.pipeline.RunSpec;
import org.visitortracker.pipeline.SingleThreadRunner;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * The metrics ratchet (after norfair's): the default configuration is run on every shared MOT15
 * sequence with ground truth (Faster R-CNN boxes alone), on the same with the offline refinement
 * ({@code tracker.interpolate=true}, reported apart from the online figures), on the same sequences at a third of their frame
 * rate (every third frame of det.txt and gt: 2.3 to 10 fps, below the rates the defaults were tuned at,
 * docs/tracker.md "Frame rates below the tuning data's") and on PETS09-S2L1 from the demo video, scored,
 * and compared with the checked-in baseline {@code src/test/resources/ratchet/baseline.json}. A figure
 * more than {@link #TOLERANCE} below its baseline fails the build. After an improvement, raise the
 * baseline: {@code mvn test -Dtest=MetricsRatchetTest -Dratchet.update=true}, and commit it.
 */
class MetricsRatchetTest {
    static final double TOLERANCE = 0.002;
    static final Path BASELINE = Path.of("src/test/resources/ratchet/baseline.json");
    static final List<String> SEQUENCES = List.of("ADL-Rundle-8", "ETH-Pedcross2", "ETH-Sunnyday", "KITTI-17",
            "PETS09-S2L1", "TUD-Campus", "TUD-Stadtmitte");
    static final List<String> FIGURES = List.of("MOTA", "IDF1", "HOTA");
    static final int STRIDE = 3;

    @Test
    void noFigureFallsBelowItsBaseline() throws Exception {
        Path root = Path.of(System.getProperty("mot.root", "../shared/mot15/train"));
        assumeTrue(Files.isDirectory(root), "MOT15 not found at " + root);
        Settings settings = Settings.load(Path.of("agents.properties"));
        Path out = Files.createTempDirectory("vt-ratchet");
        Map<String, Map<String, Double>> measured = new TreeMap<>();
        MotScorer scorer = new MotScorer();
        measureDetOnly("det", root, SEQUENCES, settings, scorer, out, measured);
        measureDetOnly("det-offline", root, SEQUENCES, settings.with("tracker.interpolate", "true"), scorer, out, measured);
        Path slow = out.resolve("stride" + STRIDE);
        for (String seq : SEQUENCES) subsample(root.resolve(seq), slow.resolve(seq), STRIDE);
        measureDetOnly("det-stride" + STRIDE, slow, SEQUENCES, settings, scorer, out, measured);
        Path video = Path.of("data/vtest.avi");
        if (Files.isRegularFile(video)) {
            Path res = out.resolve("video").resolve("PETS09-S2L1.txt");
            ConfiguredPipeline p = new ConfiguredPipeline(new RunSpec(video.toString(), null, Path.of("data/vtest.seqinfo.ini"), "PETS09-S2L1", 0), settings);
            SingleThreadRunner.run(new RunContext(p, null, res, null));
            measured.put("video/PETS09-S2L1", figures(scorer.scoreFiles(root.resolve("PETS09-S2L1/gt/gt.txt"), res)));
        }

        ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        if (Boolean.getBoolean("ratchet.update")) {
            json.writeValue(BASELINE.toFile(), measured);
            System.out.println("ratchet baseline written to " + BASELINE);
            return;
        }
        assertTrue(Files.isRegularFile(BASELINE), "no baseline; write one with -Dratchet.update=true");
        @SuppressWarnings("unchecked")
        Map<String, Map<String, Double>> baseline = json.readValue(BASELINE.toFile(), Map.class);
        List<String> regressions = new ArrayList<>(), improvements = new ArrayList<>();
        StringBuilder table = new StringBuilder(String.format(Locale.ROOT, "%-28s %8s %8s %8s%n", "run", "MOTA", "IDF1", "HOTA"));
        for (Map.Entry<String, Map<String, Double>> e : measured.entrySet()) {
            Map<String, Double> base = baseline.get(e.getKey());
            table.append(String.format(Locale.ROOT, "%-28s %8.4f %8.4f %8.4f%n", e.getKey(),
                    e.getValue().get("MOTA"), e.getValue().get("IDF1"), e.getValue().get("HOTA")));
            if (base == null) continue;
            for (String f : FIGURES) {
                double now = e.getValue().get(f), was = ((Number) base.get(f)).doubleValue();
                if (now < was - TOLERANCE) regressions.add(String.format(Locale.ROOT, "%s %s %.4f < baseline %.4f", e.getKey(), f, now, was));
                if (now > was + 0.005) improvements.add(e.getKey() + " " + f);
            }
        }
        System.out.print(table);
        if (!improvements.isEmpty()) {
            System.out.println("improved beyond the baseline (raise it with -Dratchet.update=true): " + improvements);
        }
        assertTrue(regressions.isEmpty(), "metrics regressed:\n" + String.join("\n", regressions) + "\n" + table);
    }

    /** Our tracker on each sequence's det.txt under {@code root}, scored as {@code prefix/SEQ} and {@code prefix/OVERALL}. */
    static void measureDetOnly(String prefix, Path root, List<String> sequences, Settings settings, MotScorer scorer, Path out,
                               Map<String, Map<String, Double>> measured) {
        List<MotMetrics> all = new ArrayList<>();
        for (String seq : sequences) {
            Path dir = root.resolve(seq);
            Path res = out.resolve(prefix).resolve(seq + ".txt");
            ConfiguredPipeline p = new ConfiguredPipeline(new RunSpec(null, dir.resolve("det/det.txt"), dir.resolve("seqinfo.ini"), seq, 0), settings);
            SingleThreadRunner.run(new RunContext(p, null, res, null));
            MotMetrics m = scorer.scoreFiles(dir.resolve("gt/gt.txt"), res);
            all.add(m);
            measured.put(prefix + "/" + seq, figures(m));
        }
        measured.put(prefix + "/OVERALL", figures(MotMetrics.combine(all)));
    }

    /**
     * Every {@code stride}-th frame of a MOT15 sequence from frame 1, renumbered 1, 2, 3..., with the frame
     * rate and length of seqinfo.ini divided accordingly (as tools/perturbation_study.py --stride).
     */
    static void subsample(Path src, Path dst, int stride) throws java.io.IOException {
        for (String f : List.of("det/det.txt", "gt/gt.txt")) {
            List<String> kept = new ArrayList<>();
            for (String line : Files.readAllLines(src.resolve(f))) {
                int comma = line.indexOf(',');
                if (comma < 0) continue;
                int k = (int) Double.parseDouble(line.substring(0, comma)) - 1;
                if (k % stride == 0) kept.add((k / stride + 1) + line.substring(comma));
            }
            Files.createDirectories(dst.resolve(f).getParent());
            Files.write(dst.resolve(f), kept);
        }
        List<String> info = new ArrayList<>();
        for (String line : Files.readAllLines(src.resolve("seqinfo.ini"))) {
            String[] kv = line.split("=", 2);
            if (kv[0].equals("frameRate")) line = "frameRate=" + Double.parseDouble(kv[1]) / stride;
            else if (kv[0].equals("seqLength")) line = "seqLength=" + ((Integer.parseInt(kv[1].trim()) - 1) / stride + 1);
            info.add(line);
        }
        Files.write(dst.resolve("seqinfo.ini"), info);
    }

    static Map<String, Double> figures(MotMetrics m) {
        Map<String, Object> j = m.toJsonMap();
        Map<String, Double> f = new TreeMap<>();
        for (String k : FIGURES) f.put(k, Math.round(((Number) j.get(k)).doubleValue() * 1e6) / 1e6);
        return f;
    }
}

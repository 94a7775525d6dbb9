package org.visitortracker.core.histogram;

import org.opencv.core.Mat;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.cv.OpenCv;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotRow;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.FrameData;
import org.visitortracker.pipeline.MatCodec;
import org.visitortracker.pipeline.RunSpec;
import org.visitortracker.pipeline.Stages;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Measuring tool (not a test): how well an appearance descriptor tells people apart, independent of
 * the tracker. Decodes a video, runs the configured background model, and every STEP frames extracts
 * descriptors of the annotated (conf 1) boxes that no other annotated box covers by more than 20 %
 * (appearance, not occlusion), once per named {@code histogram.*} setting. Then over all pairs of such
 * samples at least one second apart: same person vs different people, HISTCMP_CORREL.
 * Each measure is printed: HISTCMP_CORREL, then the Bhattacharyya coefficient ("BC").
 * Prints AUC (probability that a same-person pair is more similar than a different-person pair),
 * the share of pairs above 0.8 (the paper's threshold) and above 0.5, and the share of same-person pairs above
 * the similarity that only 1 % / 5 % of different-person pairs reach (what a re-entry threshold can
 * recover at that impostor rate).
 *
 * <pre>
 * tools/run-java.sh org.visitortracker.core.histogram.DescriptorStudy data/vtest.avi \
 *     ../shared/mot15/train/PETS09-S2L1/gt/gt.txt 7 5 base= parts=parts:2 achromatic=achromaticBins:8
 * </pre>
 * Each variant is NAME=key:value,key:value with keys relative to {@code histogram.}.
 */
public final class DescriptorStudy {
    private DescriptorStudy() {}

    record Sample(int id, int frame, ColorHistogram[] d) {}

    public static void main(String[] args) throws Exception {
        OpenCv.load();
        String video = args[0];
        Map<Integer, List<MotRow>> gt = MotFile.readByFrame(Path.of(args[1]));
        double fps = Double.parseDouble(args[2]);
        int step = Integer.parseInt(args[3]);
        Map<String, HistogramConfig> variants = new LinkedHashMap<>();
        for (int i = 4; i < args.length; i++) {
            String[] nv = args[i].split("=", 2);
            Map<String, String> kv = new HashMap<>();
            if (nv.length > 1 && !nv[1].isEmpty()) {
                for (String p : nv[1].split(",")) {
                    String[] k = p.split(":", 2);
                    kv.put(HistogramConfig.PREFIX + k[0], k[1]);
                }
            }
            variants.put(nv[0], HistogramConfig.from(Settings.of(kv)));
        }
        List<HistogramExtractor> ex = new ArrayList<>();
        for (HistogramConfig c : variants.values()) ex.add(new HistogramExtractor(c));
        List<Sample> samples = new ArrayList<>();
        ConfiguredPipeline p = new ConfiguredPipeline(new RunSpec(video, null, null, null, 0), Settings.empty());
        try (Stages.FrameReader reader = p.openFrames(); Stages.MotionStage motion = p.newMotionStage()) {
            Mat bgr = new Mat();
            for (int k = 1; reader.next(bgr); k++) {
                FrameData data = motion.process(k, bgr);
                if (k % step != 0) continue;
                List<MotRow> rows = gt.getOrDefault(k, List.of());
                List<Detection> dets = new ArrayList<>();
                List<Integer> ids = new ArrayList<>();
                for (MotRow r : rows) {
                    if (r.conf() <= 0) continue;
                    BoundingBox b = r.box();
                    if (b.x() < 0 || b.y() < 0 || b.right() > bgr.cols() || b.bottom() > bgr.rows()) continue;
                    boolean occluded = false;
                    for (MotRow o : rows) {
                        if (o == r) continue;
                        if (intersection(b, o.box()) > 0.2 * b.width() * b.height()) occluded = true;
                    }
                    if (occluded) continue;
                    dets.add(new Detection(k, b, 1));
                    ids.add(r.id());
                }
                if (dets.isEmpty()) continue;
                Mat frame = MatCodec.bgr(data), mask = data.mask() == null ? null : MatCodec.mask(data);
                List<List<ColorHistogram>> per = new ArrayList<>();
                for (HistogramExtractor e : ex) per.add(e.extractAll(frame, dets, mask));
                for (int i = 0; i < dets.size(); i++) {
                    ColorHistogram[] d = new ColorHistogram[ex.size()];
                    for (int v = 0; v < ex.size(); v++) d[v] = per.get(v).get(i);
                    samples.add(new Sample(ids.get(i), k, d));
                }
            }
        }
        int minGap = (int) Math.round(fps);
        System.out.printf(Locale.ROOT, "%n%d samples, pairs at least %d frames apart%n", samples.size(), minGap);
        System.out.printf(Locale.ROOT, "%-18s %5s %6s %9s %9s %9s %9s %10s %10s%n", "variant", "bins", "AUC", "same>0.8", "diff>0.8", "same>0.5", "diff>0.5", "TPR@FPR1%", "TPR@FPR5%");
        for (boolean bc : new boolean[] {false, true}) {
        int v = 0;
        for (Map.Entry<String, HistogramConfig> e : variants.entrySet()) {
            List<Double> same = new ArrayList<>(), diff = new ArrayList<>();
            for (int i = 0; i < samples.size(); i++) {
                for (int j = i + 1; j < samples.size(); j++) {
                    Sample a = samples.get(i), b = samples.get(j);
                    if (Math.abs(a.frame() - b.frame()) < minGap) continue;
                    double c = bc ? a.d()[v].bhattacharyya(b.d()[v]) : a.d()[v].correlation(b.d()[v]);
                    (a.id() == b.id() ? same : diff).add(c);
                }
            }
            double[] s = same.stream().mapToDouble(Double::doubleValue).sorted().toArray();
            double[] d = diff.stream().mapToDouble(Double::doubleValue).sorted().toArray();
            System.out.printf(Locale.ROOT, "%-18s %5d %6.3f %9.3f %9.3f %9.3f %9.3f %10.3f %10.3f%n", (bc ? "BC " : "") + e.getKey(),
                    e.getValue().parts() * e.getValue().binsPerPart(), auc(s, d), above(s, 0.8), above(d, 0.8), above(s, 0.5), above(d, 0.5),
                    above(s, d[(int) (0.99 * (d.length - 1))]), above(s, d[(int) (0.95 * (d.length - 1))]));
            System.out.printf(Locale.ROOT, "%-18s same-person quantiles 5/10/50 %%: %.3f %.3f %.3f; different-person 50/90/99/99.9 %%: %.3f %.3f %.3f %.3f%n", "",
                    q(s, 0.05), q(s, 0.10), q(s, 0.5), q(d, 0.5), q(d, 0.9), q(d, 0.99), q(d, 0.999));
            v++;
        }
        }
        for (HistogramExtractor e : ex) e.close();
    }

    private static double q(double[] sorted, double p) {
        return sorted[(int) (p * (sorted.length - 1))];
    }

    private static double intersection(BoundingBox a, BoundingBox b) {
        double w = Math.min(a.right(), b.right()) - Math.max(a.x(), b.x());
        double h = Math.min(a.bottom(), b.bottom()) - Math.max(a.y(), b.y());
        return w > 0 && h > 0 ? w * h : 0;
    }

    /** Share of sorted values strictly above t. */
    private static double above(double[] sorted, double t) {
        int i = Arrays.binarySearch(sorted, t);
        if (i < 0) i = -i - 1;
        else while (i < sorted.length && sorted[i] <= t) i++;
        return (double) (sorted.length - i) / sorted.length;
    }

    /** Mann-Whitney AUC of two sorted samples (ties count a half). */
    private static double auc(double[] same, double[] diff) {
        double wins = 0;
        int lo = 0, hi = 0;
        for (double x : same) {
            while (lo < diff.length && diff[lo] < x) lo++;
            hi = Math.max(hi, lo);
            while (hi < diff.length && diff[hi] <= x) hi++;
            wins += lo + 0.5 * (hi - lo);
        }
        return wins / ((double) same.length * diff.length);
    }
}

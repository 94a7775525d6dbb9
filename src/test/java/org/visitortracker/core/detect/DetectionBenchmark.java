package org.visitortracker.core.detect;

import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;
import org.visitortracker.config.Settings;
import org.visitortracker.core.geometry.Calibration;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.cv.OpenCv;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotRow;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;

/**
 * Runs a detector over a video, writes MOT det.txt and prints precision / recall at IoU 0.5 against a gt.txt
 * (rows with conf 0 ignored: detections matching them count neither way) and frames per second.
 * Matching per frame is greedy by IoU, the usual detection-benchmark convention.
 * <p>Usage: {@code DetectionBenchmark <video> <gt.txt|-> <calibration|-> <out det.txt> [key=value ...]}
 * where the keys are {@code detector.*} settings, plus {@code bench.frames=N} to stop early.
 */
public final class DetectionBenchmark {
    public static void main(String[] args) throws IOException {
        if (args.length < 4) {
            System.err.println("usage: DetectionBenchmark <video> <gt.txt|-> <calibration|-> <out det.txt> [key=value ...]");
            System.exit(2);
        }
        OpenCv.load();
        Settings s = Settings.empty();
        for (int i = 4; i < args.length; i++) {
            int eq = args[i].indexOf('=');
            s = s.with(args[i].substring(0, eq), args[i].substring(eq + 1));
        }
        int maxFrames = s.getInt("bench.frames", Integer.MAX_VALUE, 1, Integer.MAX_VALUE);
        DetectorConfig cfg = DetectorConfig.from(s);
        Calibration cal = args[2].equals("-") ? null : Calibration.load(Path.of(args[2]));
        List<Detection> all = new ArrayList<>();
        java.util.Set<Integer> dump = new java.util.HashSet<>();
        for (String f : s.getString("bench.dump", "").split(",")) if (!f.isBlank()) dump.add(Integer.parseInt(f.strip()));
        List<MotRow> gtRows = args[1].equals("-") ? List.of() : MotFile.read(Path.of(args[1]));
        Path out = Path.of(args[3]);
        VideoCapture cap = new VideoCapture(args[0], Videoio.CAP_FFMPEG);
        if (!cap.isOpened()) throw new IllegalArgumentException("cannot open " + args[0]);
        Mat frame = new Mat();
        long detectNs = 0, trackNs = 0, t0 = System.nanoTime();
        long cpu0 = processCpuNanos();
        int n = 0;
        boolean track = s.getBoolean("bench.track", true);
        // vtest.avi's container says 10 fps, PETS09-S2L1 is 7 fps: the tracker's seconds need the true rate
        double fps = s.getDouble("bench.fps", 7, 0.1, 1000);
        boolean useHints = s.getBoolean("bench.hints", true);
        List<BoundingBox> hints = List.of();
        org.visitortracker.core.histogram.HistogramConfig hcfg = org.visitortracker.core.histogram.HistogramConfig.from(s);
        org.visitortracker.core.track.TrackerConfig tcfg = org.visitortracker.core.track.TrackerConfig.from(s);
        org.visitortracker.core.track.MultiObjectTracker tracker = track
                ? org.visitortracker.core.track.Trackers.create(tcfg, fps) : null;
        List<TrackedObject> tracks = new ArrayList<>();
        if (!s.unknownKeys().isEmpty()) throw new IllegalArgumentException("unknown keys " + s.unknownKeys());
        try (PersonDetector det = Detectors.create(cfg, cal);
             org.visitortracker.core.histogram.HistogramExtractor hist = new org.visitortracker.core.histogram.HistogramExtractor(hcfg)) {
            while (n < maxFrames && cap.read(frame) && !frame.empty()) {
                n++;
                long a = System.nanoTime();
                List<Detection> found = det.detect(n, frame, hints);
                long b = System.nanoTime();
                detectNs += b - a;
                if (tracker != null) {
                    var apps = hist.extractAll(frame, found, det.lastMask());
                    var tracked = tracker.update(n, found, apps).tracked();
                    tracks.addAll(tracked);
                    if (useHints) {
                        hints = new ArrayList<>();
                        for (var t : tracked) hints.add(t.box());
                    }
                    trackNs += System.nanoTime() - b;
                }
                all.addAll(found);
                if (dump.contains(n)) dump(frame, det.lastMask(), found, gtRows, n, out);
            }
        }
        if (tracker != null) tracks = tracker.finish(tracks);
        double total = (System.nanoTime() - t0) / 1e9;
        double cpu = (processCpuNanos() - cpu0) / 1e9;
        cap.release();
        if (out.getParent() != null) Files.createDirectories(out.getParent());
        try (BufferedWriter w = Files.newBufferedWriter(out)) {
            for (Detection d : all) {
                BoundingBox b = d.box();
                w.write(String.format(Locale.ROOT, "%d,-1,%.2f,%.2f,%.2f,%.2f,%.4f,-1,-1,-1%n", d.frame(), b.x(), b.y(), b.width(), b.height(), d.confidence()));
            }
        }
        System.out.printf(Locale.ROOT, "method=%s frames=%d detections=%d detect-fps=%.1f track+histogram-fps=%.1f end-to-end-fps=%.1f (decode+detect+histograms+track)%n",
                cfg.method(), n, all.size(), n / (detectNs / 1e9), trackNs == 0 ? 0 : n / (trackNs / 1e9), n / total);
        // wall-clock fps depends on what else the machine runs; frames per CPU-second of this process (all its
        // threads, JIT and GC included) is what one free core would give
        System.out.printf(Locale.ROOT, "cpu-seconds=%.1f frames-per-cpu-second=%.1f wall-seconds=%.1f%n", cpu, n / cpu, total);
        if (!args[1].equals("-")) {
            double[] pr = precisionRecall(MotFile.read(Path.of(args[1])), all, n, 0.5);
            System.out.printf(Locale.ROOT, "precision=%.3f recall=%.3f tp=%d fp=%d fn=%d%n", pr[0], pr[1], (int) pr[2], (int) pr[3], (int) pr[4]);
            if (tracker != null) {
                Path tf = out.resolveSibling(out.getFileName().toString().replaceFirst("\\.txt$", "") + ".tracks.txt");
                MotFile.writeResults(tf, tracks);
                List<MotRow> gtIn = new ArrayList<>();
                for (MotRow r : gtRows) if (r.frame() <= n) gtIn.add(r);
                var m = new org.visitortracker.metrics.MotEvaluator().evaluate(gtIn, MotFile.read(tf));
                System.out.printf(Locale.ROOT, "tracker=%s MOTA=%.3f IDF1=%.3f HOTA=%.3f FP=%d FN=%d IDSW=%d (%s)%n",
                        tcfg.method(), m.mota(), m.idf1(), m.hota(), m.fp(), m.fn(), m.idsw(), tf);
            }
        }
    }

    private static long processCpuNanos() {
        var os = java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        return os instanceof com.sun.management.OperatingSystemMXBean sun ? sun.getProcessCpuTime() : 0;
    }

    /** Debug picture: gt green, detections red (thickness by confidence), mask in the blue channel. */
    private static void dump(Mat frame, Mat mask, List<Detection> dets, List<MotRow> gt, int n, Path out) {
        Mat img = frame.clone();
        if (mask != null) {
            List<Mat> ch = new ArrayList<>();
            org.opencv.core.Core.split(img, ch);
            org.opencv.core.Core.max(ch.get(0), mask, ch.get(0));
            org.opencv.core.Core.merge(ch, img);
        }
        for (MotRow r : gt) if (r.frame() == n) rect(img, r.box(), new org.opencv.core.Scalar(0, 255, 0), 1);
        for (Detection d : dets) rect(img, d.box(), new org.opencv.core.Scalar(0, 0, 255), d.confidence() > 0.5 ? 2 : 1);
        org.opencv.imgcodecs.Imgcodecs.imwrite(out.resolveSibling("frame-" + n + ".png").toString(), img);
    }

    private static void rect(Mat img, BoundingBox b, org.opencv.core.Scalar c, int t) {
        org.opencv.imgproc.Imgproc.rectangle(img, new org.opencv.core.Point(b.x(), b.y()), new org.opencv.core.Point(b.right(), b.bottom()), c, t);
    }

    /** {precision, recall, tp, fp, fn} over frames 1..lastFrame. */
    public static double[] precisionRecall(List<MotRow> gt, List<Detection> dets, int lastFrame, double iou) {
        Map<Integer, List<MotRow>> g = new TreeMap<>();
        for (MotRow r : gt) if (r.frame() <= lastFrame) g.computeIfAbsent(r.frame(), k -> new ArrayList<>()).add(r);
        Map<Integer, List<Detection>> d = new TreeMap<>();
        for (Detection x : dets) d.computeIfAbsent(x.frame(), k -> new ArrayList<>()).add(x);
        long tp = 0, fp = 0, fn = 0;
        for (int f = 1; f <= lastFrame; f++) {
            List<MotRow> gs = g.getOrDefault(f, List.of());
            List<Detection> ds = d.getOrDefault(f, List.of());
            record Pair(int gi, int di, double iou) {}
            List<Pair> pairs = new ArrayList<>();
            for (int i = 0; i < gs.size(); i++)
                for (int j = 0; j < ds.size(); j++) {
                    double v = gs.get(i).box().iou(ds.get(j).box());
                    if (v >= iou) pairs.add(new Pair(i, j, v));
                }
            pairs.sort(Comparator.comparingDouble(Pair::iou).reversed());
            boolean[] gUsed = new boolean[gs.size()], dUsed = new boolean[ds.size()];
            for (Pair p : pairs) {
                if (gUsed[p.gi] || dUsed[p.di]) continue;
                gUsed[p.gi] = true;
                dUsed[p.di] = true;
                if (gs.get(p.gi).conf() != 0) tp++;
            }
            for (int i = 0; i < gs.size(); i++) if (!gUsed[i] && gs.get(i).conf() != 0) fn++;
            for (int j = 0; j < ds.size(); j++) if (!dUsed[j]) fp++;
        }
        return new double[]{tp / (double) Math.max(1, tp + fp), tp / (double) Math.max(1, tp + fn), tp, fp, fn};
    }
}

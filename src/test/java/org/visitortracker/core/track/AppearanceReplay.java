package org.visitortracker.core.track;

import org.opencv.core.Mat;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.cv.OpenCv;
import org.visitortracker.mot.MotFile;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.FrameData;
import org.visitortracker.pipeline.RunSpec;
import org.visitortracker.pipeline.Stages;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Properties;

/**
 * Measuring tool for the tracker's appearance terms (not a test): the detector and the histogram stage
 * are slow (about 50 s for PETS09-S2L1) while the tracker takes milliseconds, so this caches the
 * per-frame detections and histograms of a video once and replays the tracker on them with any
 * {@code -Dtracker.*} settings.
 *
 * <pre>
 * # cache (the configured detector, or det.txt boxes with --detections) from the project root:
 * tools/run-java.sh org.visitortracker.core.track.AppearanceReplay cache data/vtest.avi out/vtest.cache [DET_TXT]
 * # replay (frame rate of the source given explicitly):
 * NO_BUILD=1 tools/run-java.sh -Dtracker.appearance-weight=1 org.visitortracker.core.track.AppearanceReplay replay out/vtest.cache 7 out/replay.txt
 * </pre>
 * The cache is text: a line {@code F frame count}, then per detection {@code x y w h score} and the
 * histogram bins (or {@code -} when there is none). Settings: ./agents.properties, then {@code -D}
 * system properties of the same keys. Replaying with the same settings gives the same rows as
 * {@code bin/visitor-tracker run} (same objects called in the same order as {@code SingleThreadRunner}).
 */
public final class AppearanceReplay {
    private AppearanceReplay() {}

    public static void main(String[] args) throws IOException {
        if (args.length >= 3 && args[0].equals("cache")) {
            cache(args[1], Path.of(args[2]), args.length > 3 ? Path.of(args[3]) : null);
        } else if (args.length == 4 && args[0].equals("replay")) {
            List<TrackedObject> rows = replay(Path.of(args[1]), Double.parseDouble(args[2]), settings());
            MotFile.writeResults(Path.of(args[3]), rows);
        } else {
            System.err.println("usage: AppearanceReplay cache VIDEO CACHE [DET_TXT] | replay CACHE FPS OUT.txt");
            System.exit(2);
        }
    }

    static Settings settings() {
        Settings s = Files.isRegularFile(Path.of("agents.properties")) ? Settings.load(Path.of("agents.properties")) : Settings.empty();
        Properties sys = System.getProperties();
        for (String k : sys.stringPropertyNames()) {
            if (k.startsWith(TrackerConfig.PREFIX) || k.startsWith("detector.") || k.startsWith("histogram.")) s = s.with(k, sys.getProperty(k));
        }
        return s;
    }

    static void cache(String video, Path out, Path detections) throws IOException {
        OpenCv.load();
        ConfiguredPipeline p = new ConfiguredPipeline(new RunSpec(video, detections, null, null, 0), settings());
        try (BufferedWriter w = Files.newBufferedWriter(out);
             Stages.FrameReader reader = p.openFrames(); Stages.MotionStage motion = p.newMotionStage();
             Stages.ObjectStage objects = p.newObjectStage()) {
            Stages.AppearanceStage appearance = p.newAppearanceStage();
            Mat bgr = new Mat();
            for (int k = 1; reader.next(bgr); k++) {
                FrameData data = motion.process(k, bgr);
                List<Detection> dets = objects.detect(data);
                List<ColorHistogram> hists = appearance.histograms(data, dets);
                w.write("F " + k + " " + dets.size() + "\n");
                for (int i = 0; i < dets.size(); i++) {
                    Detection d = dets.get(i);
                    BoundingBox b = d.box();
                    StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, "%s %s %s %s %s",
                            b.x(), b.y(), b.width(), b.height(), d.confidence()));
                    ColorHistogram h = hists == null ? null : hists.get(i);
                    if (h == null) sb.append(" -");
                    else for (int j = 0; j < h.size(); j++) sb.append(' ').append(h.bin(j));
                    w.write(sb.append('\n').toString());
                }
            }
        } catch (Exception e) {
            throw e instanceof IOException io ? io : new IOException(e);
        }
    }

    static List<TrackedObject> replay(Path cache, double fps, Settings s) throws IOException {
        MultiObjectTracker tracker = Trackers.create(TrackerConfig.from(s), fps);
        List<TrackedObject> rows = new ArrayList<>();
        try (BufferedReader r = Files.newBufferedReader(cache)) {
            String line;
            while ((line = r.readLine()) != null) {
                String[] f = line.split(" ");
                int frame = Integer.parseInt(f[1]), n = Integer.parseInt(f[2]);
                List<Detection> dets = new ArrayList<>(n);
                List<ColorHistogram> hists = new ArrayList<>(n);
                for (int i = 0; i < n; i++) {
                    String[] t = r.readLine().split(" ");
                    dets.add(new Detection(frame, new BoundingBox(Double.parseDouble(t[0]), Double.parseDouble(t[1]),
                            Double.parseDouble(t[2]), Double.parseDouble(t[3])), Double.parseDouble(t[4])));
                    if (t[5].equals("-")) {
                        hists.add(null);
                    } else {
                        float[] bins = new float[t.length - 5];
                        for (int j = 0; j < bins.length; j++) bins[j] = Float.parseFloat(t[5 + j]);
                        hists.add(new ColorHistogram(bins));
                    }
                }
                rows.addAll(tracker.update(frame, dets, hists).tracked());
            }
        }
        return tracker.finish(rows);
    }
}

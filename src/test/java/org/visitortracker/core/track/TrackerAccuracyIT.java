package org.visitortracker.core.track;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.SeqInfo;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.TreeMap;
import java.util.stream.Stream;

/**
 * Accuracy harness (not a unit test; Surefire runs it only when named): runs the configured tracker on
 * every {@code <mot.root>/<SEQ>/det/det.txt} (detections only, no frames, every box kept as SORT does),
 * frame rate from seqinfo.ini, and writes {@code <out>/<SEQ>.txt}. Score with {@code tools/score_mot.py}.
 *
 * <pre>
 * mvn -q -B test -Dtest=TrackerAccuracyIT -Dtracker.eval.out=target/eval/visitor [-Dtracker.method=paper ...]
 * </pre>
 * Every {@code -Dtracker.*} system property is passed to {@link TrackerConfig#from}.
 */
class TrackerAccuracyIT {

    @Test
    void writeResults() throws IOException {
        String out = System.getProperty("tracker.eval.out");
        String root = System.getProperty("mot.root");
        Assumptions.assumeTrue(out != null && root != null && Files.isDirectory(Path.of(root)),
                "set -Dtracker.eval.out and have mot.root");
        run(Path.of(root), Path.of(out), settingsFromSystem());
    }

    public static void main(String[] args) throws IOException {
        if (args.length != 2) {
            System.err.println("usage: TrackerAccuracyIT MOT_ROOT OUT_DIR   (tracker.* keys as -D system properties)");
            System.exit(2);
        }
        run(Path.of(args[0]), Path.of(args[1]), settingsFromSystem());
    }

    static Settings settingsFromSystem() {
        Properties p = new Properties();
        for (String k : System.getProperties().stringPropertyNames()) {
            if (k.startsWith(TrackerConfig.PREFIX) && !k.startsWith("tracker.eval.")) p.setProperty(k, System.getProperty(k));
        }
        return new Settings(p);
    }

    static void run(Path root, Path out, Settings settings) throws IOException {
        TrackerConfig cfg = TrackerConfig.from(settings);
        if (!settings.unknownKeys().isEmpty()) throw new IllegalArgumentException("unknown keys " + settings.unknownKeys());
        List<Path> seqs;
        try (Stream<Path> s = Files.list(root)) {
            seqs = s.filter(p -> Files.exists(p.resolve("det/det.txt"))).sorted().toList();
        }
        Files.createDirectories(out);
        for (Path seq : seqs) {
            SeqInfo info = SeqInfo.read(seq.resolve("seqinfo.ini"));
            TreeMap<Integer, List<Detection>> dets = MotFile.readDetections(seq.resolve("det/det.txt"), 0);
            List<TrackedObject> rows = track(cfg, info.frameRate(), info.length(), dets);
            MotFile.writeResults(out.resolve(seq.getFileName() + ".txt"), rows);
        }
    }

    static List<TrackedObject> track(TrackerConfig cfg, double fps, int length, Map<Integer, List<Detection>> dets) {
        MultiObjectTracker tracker = Trackers.create(cfg, fps);
        List<TrackedObject> rows = new ArrayList<>();
        int last = Math.max(length, dets.isEmpty() ? 0 : ((TreeMap<Integer, List<Detection>>) dets).lastKey());
        for (int f = 1; f <= last; f++) {
            rows.addAll(tracker.update(f, dets.getOrDefault(f, List.of()), null).tracked());
        }
        return tracker.finish(rows);
    }
}

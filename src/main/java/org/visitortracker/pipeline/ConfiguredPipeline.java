package org.visitortracker.pipeline;

import org.opencv.core.Mat;
import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;
import org.visitortracker.core.analysis.GroundProjection;
import org.visitortracker.core.detect.BackgroundModel;
import org.visitortracker.core.detect.DetectorConfig;
import org.visitortracker.core.detect.FrameSourceConfig;
import org.visitortracker.core.detect.Detectors;
import org.visitortracker.core.detect.ObjectDetector;
import org.visitortracker.core.histogram.HistogramConfig;
import org.visitortracker.core.histogram.HistogramExtractor;
import org.visitortracker.core.geometry.Calibration;
import org.visitortracker.core.geometry.Point2;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.track.LostVisitorSearch;
import org.visitortracker.core.track.MultiObjectTracker;
import org.visitortracker.core.track.TrackerConfig;
import org.visitortracker.core.track.Trackers;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.SeqInfo;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The pipeline as {@code agents.properties} and the launcher's options describe it. Validates every
 * setting when built, so a bad value fails before any agent starts.
 */
public final class ConfiguredPipeline implements PipelineFactory {
    private final RunSpec spec;
    private final DetectorConfig detector;
    private final TrackerConfig tracker;
    private final AnalysisConfig analysis;
    private final Calibration calibration;
    private final HistogramConfig histogram;
    private final FrameSourceConfig sourceConfig;
    private final double minScore;
    private final String name;
    private final double fps;
    private final int width, height, maxFrames;
    private final TreeMap<Integer, List<Detection>> detections;

    public ConfiguredPipeline(RunSpec spec, Settings s) {
        this.spec = spec;
        detector = DetectorConfig.from(s);
        TrackerConfig t = TrackerConfig.from(s);
        // tracker.high-score is for det.txt boxes (Faster R-CNN: 39-51 % of its 0.6-0.9 boxes are people on
        // PETS09); our own detector's scores mean more (94 % in that band), so it brings its own split.
        tracker = spec.detections() == null && spec.source() != null ? t.withHighScore(detector.trackerHighScore()) : t;
        analysis = AnalysisConfig.from(s);
        histogram = HistogramConfig.from(s);
        sourceConfig = FrameSourceConfig.from(s);
        minScore = s.getDouble("detections.min-score", 0, -1e9, 1e9);

        SeqInfo seq = spec.seqinfo() == null ? null : SeqInfo.read(spec.seqinfo());
        FrameReaders.Probe probe = spec.source() == null ? null : FrameReaders.probe(spec.source(), sourceConfig);
        if (probe == null && seq == null) {
            throw new IllegalArgumentException("--detections without --source needs --seqinfo (frame rate and size)");
        }
        // a source names the run by its own name (vtest.avi -> vtest); seqinfo.ini lends frame rate and size
        name = spec.sequenceName() != null ? spec.sequenceName()
                : spec.source() != null ? baseName(spec.source())
                : seq.name();
        double f = seq != null ? seq.frameRate() : probe.fps();
        if (!(f > 0)) f = sourceConfig.folderFrameRate(); // a camera that declares no rate
        fps = f;
        width = probe != null ? probe.width() : seq.width();
        height = probe != null ? probe.height() : seq.height();
        int length = seq != null ? seq.length() : (int) Math.max(0, probe.frames());
        maxFrames = spec.maxFrames() > 0 ? (length > 0 ? Math.min(length, spec.maxFrames()) : spec.maxFrames()) : length;
        detections = spec.detections() == null ? null : MotFile.readDetections(spec.detections(), minScore);
        calibration = loadCalibration(s.getString("geometry.calibration", "auto"), name);
        if (detector.method() != DetectorConfig.Method.CONTOUR && calibration == null && detections == null) {
            throw new ConfigException("detector.method", detector.method().name().toLowerCase().replace('_', '-')
                    + " needs a ground-plane calibration (geometry.calibration); none found for " + name
                    + "; use detector.method=contour or give geometry.calibration=FILE");
        }
    }

    private static Calibration loadCalibration(String key, String sequence) {
        if (key.equals("none")) return null;
        Path p;
        if (key.equals("auto")) {
            p = Path.of("data", "calibration", sequence + ".properties");
            if (!Files.isRegularFile(p)) {
                // aliases.properties maps other names of a calibrated scene (vtest = PETS09-S2L1) to its file
                Path aliases = Path.of("data", "calibration", "aliases.properties");
                if (!Files.isRegularFile(aliases)) return null;
                String target = Settings.load(aliases).getString(sequence, null);
                if (target == null) return null;
                p = Path.of("data", "calibration", target + ".properties");
                if (!Files.isRegularFile(p)) return null;
            }
        } else {
            p = Path.of(key);
            if (!Files.isRegularFile(p)) throw new ConfigException("geometry.calibration", "file not found: " + key);
        }
        return Calibration.load(p);
    }

    static String baseName(String source) {
        String s = source.replaceAll("[/\\\\]+$", "");
        int slash = Math.max(s.lastIndexOf('/'), s.lastIndexOf('\\'));
        String b = s.substring(slash + 1);
        if (FrameReaders.isUrl(source)) return "camera";
        if (b.equals("img1") && slash > 0) return baseName(s.substring(0, slash));
        int dot = b.lastIndexOf('.');
        return dot > 0 ? b.substring(0, dot) : b;
    }

    @Override public String sequenceName() { return name; }
    @Override public double frameRate() { return fps; }
    @Override public int width() { return width; }
    @Override public int height() { return height; }
    @Override public int maxFrames() { return maxFrames; }
    @Override public AnalysisConfig analysis() { return analysis; }
    public TrackerConfig trackerConfig() { return tracker; }
    public DetectorConfig detectorConfig() { return detector; }
    public Calibration calibration() { return calibration; }

    @Override
    public Stages.FrameReader openFrames() {
        return spec.source() == null ? null : FrameReaders.open(spec.source(), sourceConfig);
    }

    @Override
    public Stages.MotionStage newMotionStage() {
        if (spec.source() == null) {
            return new Stages.MotionStage() {
                @Override public FrameData process(int frame, Mat bgr) { return FrameData.withoutPixels(frame, width, height); }
                @Override public void close() {}
            };
        }
        BackgroundModel bg = new BackgroundModel(detector);
        return new Stages.MotionStage() {
            @Override
            public FrameData process(int frame, Mat bgr) {
                Mat mask = bg.apply(bgr);
                return new FrameData(frame, bgr.cols(), bgr.rows(), MatCodec.bytes(bgr), MatCodec.bytes(mask), bg.motionFraction());
            }

            @Override public void close() { bg.close(); }
        };
    }

    @Override
    public Stages.ObjectStage newObjectStage() {
        if (detections != null) {
            return frame -> detections.getOrDefault(frame.frame(), List.of());
        }
        ObjectDetector d = Detectors.objects(detector, calibration);
        return new Stages.ObjectStage() {
            @Override
            public List<Detection> detect(FrameData f) {
                // the background model said "no motion": nothing moves, nothing to find (as the paper's motion agent)
                if (f.motionFraction() < detector.minMotionFraction()) return List.of();
                return d.detect(f.frame(), MatCodec.bgr(f), MatCodec.mask(f));
            }

            @Override
            public void close() { d.close(); }
        };
    }

    @Override
    public Stages.AppearanceStage newAppearanceStage() {
        if (spec.source() == null) return (f, dets) -> null; // boxes alone: no pixels, no histograms
        HistogramExtractor h = new HistogramExtractor(histogram);
        return (f, dets) -> f.hasPixels() ? h.extractAll(MatCodec.bgr(f), dets, f.mask() == null ? null : MatCodec.mask(f)) : null;
    }

    @Override
    public MultiObjectTracker newTracker() {
        return Trackers.create(tracker, fps);
    }

    @Override
    public LostVisitorSearch newSearch() {
        // A fresh tracker's own search: the search agent then searches exactly as the one-thread tracker does.
        return Trackers.create(tracker, fps).search();
    }

    @Override
    public GroundProjection groundProjection() {
        if (calibration == null) return null;
        return (u, v) -> {
            Point2 g = calibration.homography().toGround(u, v);
            return new double[] {g.x(), g.y()};
        };
    }

    @Override
    public String describe() {
        Map<String, Object> m = new TreeMap<>();
        m.put("sequence", name);
        m.put("source", spec.source());
        m.put("detections", spec.detections() == null ? null : spec.detections().toString());
        m.put("detector", detector.toString());
        m.put("tracker", tracker.toString());
        m.put("analysis", analysis.toString());
        m.put("calibration", calibration == null ? null : calibration.source());
        return m.toString();
    }
}

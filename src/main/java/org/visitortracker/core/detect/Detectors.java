package org.visitortracker.core.detect;

import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.visitortracker.cv.OpenCv;
import org.visitortracker.core.geometry.Calibration;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

/** Builds the configured detectors. */
public final class Detectors {
    private Detectors() {}

    /**
     * The control agent's core for {@code detector.method}.
     *
     * @param calibration ground-plane calibration; required by {@code ground-plane} and {@code fusion}, which
     *                    cannot judge a person's size without it (null is fine for {@code contour})
     */
    public static ObjectDetector objects(DetectorConfig cfg, Calibration calibration) {
        if (cfg.method() != DetectorConfig.Method.CONTOUR && calibration == null) {
            throw new IllegalArgumentException("detector.method=" + cfg.method().name().toLowerCase(Locale.ROOT).replace('_', '-')
                    + " needs a ground-plane calibration (geometry.calibration); use detector.method=contour without one");
        }
        // Process-wide. With its own pool, OpenCV's parallel HOG scan gave the same frames different scores
        // on a busy machine (measured); the agents are the parallelism.
        OpenCv.load();
        Core.setNumThreads(cfg.opencvThreads());
        return switch (cfg.method()) {
            case CONTOUR -> {
                ContourDetector c = new ContourDetector(cfg);
                yield (frame, bgr, mask) -> c.detect(frame, mask);
            }
            case GROUND_PLANE -> new GroundPlane(cfg, calibration, false);
            case FUSION -> new GroundPlane(cfg, calibration, true);
        };
    }

    /** Background model and object detector in one, for a single-threaded run or a benchmark. */
    public static PersonDetector create(DetectorConfig cfg, Calibration calibration) {
        return new Combined(new BackgroundModel(cfg), objects(cfg, calibration));
    }

    static final class Combined implements PersonDetector {
        private final BackgroundModel bg;
        private final ObjectDetector objects;
        private Mat mask;

        Combined(BackgroundModel bg, ObjectDetector objects) {
            this.bg = bg;
            this.objects = objects;
        }

        @Override public List<Detection> detect(int frame, Mat frameBgr) {
            return detect(frame, frameBgr, List.of());
        }

        @Override public List<Detection> detect(int frame, Mat frameBgr, List<BoundingBox> hints) {
            mask = bg.apply(frameBgr);
            // the cheap test first: no motion and nobody seen last frame, nothing to look for
            return bg.hasMotion() || !hints.isEmpty() ? objects.detect(frame, frameBgr, mask, hints) : List.of();
        }
        @Override public Mat lastMask() { return mask; }
        @Override public double motionFraction() { return bg.motionFraction(); }
        @Override public void close() {
            bg.close();
            objects.close();
        }
    }

    /**
     * Fraction of a standing person's box their silhouette covers (arms and legs leave the corners empty):
     * a blob box this full is as good as a blob gets, so its confidence is its fill over this, capped at 1.
     */
    static final double SILHOUETTE_FILL = 0.5;

    /** Blobs interpreted with the person-size prior, optionally fused with HOG run on the moving regions. */
    static final class GroundPlane implements ObjectDetector {
        private final DetectorConfig cfg;
        private final GroundPlaneBlobDetector blobs;
        private final HogRegionDetector hog;
        private final Calibration cal;

        GroundPlane(DetectorConfig cfg, Calibration cal, boolean withHog) {
            this.cfg = cfg;
            this.cal = cal;
            blobs = new GroundPlaneBlobDetector(cfg, cal.personSize());
            hog = withHog ? new HogRegionDetector(cfg, cal.personSize()) : null;
        }

        @Override public List<Detection> detect(int frame, Mat frameBgr, Mat mask) {
            return detect(frame, frameBgr, mask, List.of());
        }

        @Override public List<Detection> detect(int frame, Mat frameBgr, Mat mask, List<BoundingBox> hints) {
            List<Detection> fromBlobs = new ArrayList<>();
            for (Detection d : blobs.detect(frame, mask)) {
                if (d.confidence() >= cfg.minFill()) {
                    fromBlobs.add(new Detection(d.frame(), d.box(), Math.min(1, d.confidence() / SILHOUETTE_FILL)));
                }
            }
            List<Detection> found;
            if (hog == null) {
                found = fromBlobs;
            } else {
                List<BoundingBox> regions = new ArrayList<>();
                for (GroundPlaneBlobDetector.Blob b : blobs.lastBlobs()) regions.add(b.box());
                for (BoundingBox h : hints) {
                    boolean seen = false;
                    for (GroundPlaneBlobDetector.Blob b : blobs.lastBlobs()) if (b.box().intersection(h) > 0.5 * h.area()) { seen = true; break; }
                    if (!seen) regions.add(h);
                }
                List<Detection> fromHog = new ArrayList<>();
                // a weak HOG window must stand on moving pixels; a strong one stands alone (a visitor who stopped)
                for (Detection d : hog.detect(frame, frameBgr, regions)) {
                    if (d.confidence() >= cfg.hogMinConfirm() || blobs.fill(d.box()) >= cfg.minFill()) fromHog.add(d);
                }
                found = fuse(fromBlobs, fromHog, cfg.nmsIou(), cfg.coverage(), cfg.blobWeight());
            }
            List<Detection> out = new ArrayList<>(found.size());
            for (Detection d : found) if (cal.inRegion(d.box().footX(), d.box().footY())) out.add(d);
            return out;
        }

        @Override public void close() {
            if (hog != null) hog.close();
        }
    }

    /**
     * HOG boxes are kept after non-maximum suppression; a blob box is added where HOG boxes cover less than
     * {@code coverage} of it and none overlaps it by more than {@code nmsIou} (a person HOG missed: occluded,
     * cut by the border, a colour too close to the pavement's for gradients).
     * Confidence: HOG boxes {@link #hogConfidence}, blob boxes their fill confidence times {@code blobWeight}
     * (below 1: a tracker that starts tracks only on confident boxes then waits for HOG to confirm a blob).
     */
    static List<Detection> fuse(List<Detection> blobs, List<Detection> hog, double nmsIou, double coverage, double blobWeight) {
        List<Detection> h = nms(hog, nmsIou);
        List<Detection> out = new ArrayList<>();
        for (Detection d : h) out.add(new Detection(d.frame(), d.box(), hogConfidence(d.confidence())));
        for (Detection b : blobs) {
            boolean covered = false;
            double inter = 0;
            for (Detection d : h) {
                if (d.box().iou(b.box()) > nmsIou) { covered = true; break; }
                inter += d.box().intersection(b.box());
            }
            covered |= inter >= coverage * b.box().area();
            if (!covered) out.add(new Detection(b.frame(), b.box(), b.confidence() * blobWeight));
        }
        return out;
    }

    /**
     * A HOG SVM margin s as a score in [0.5, 1): 1 - exp(-2 max(s, 0)) / 2, so 0 (the decision boundary) is 0.5,
     * 0.5 is 0.82, 1 is 0.93, 2 is 0.99: the range of a CNN detector's scores (det.txt's run 0.5 to 1), which is
     * what the tracker's thresholds are set against.
     */
    static double hogConfidence(double margin) {
        return 1 - Math.exp(-2 * Math.max(0, margin)) / 2;
    }

    /** Greedy non-maximum suppression by confidence. */
    static List<Detection> nms(List<Detection> in, double iou) {
        List<Detection> sorted = new ArrayList<>(in);
        sorted.sort(Comparator.comparingDouble(Detection::confidence).reversed());
        List<Detection> keep = new ArrayList<>();
        for (Detection d : sorted) {
            boolean ok = true;
            for (Detection k : keep) if (k.box().iou(d.box()) > iou) { ok = false; break; }
            if (ok) keep.add(d);
        }
        return keep;
    }
}

package org.visitortracker.core.detect;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

/**
 * Settings of the motion-detection and control agents' cores ({@code detector.*} keys, documented in
 * agents.properties and docs/detection.md). Sizes in pixels are at full input resolution.
 *
 * @param method            which detector: the paper's contours, ground-plane blobs, or blobs fused with HOG
 * @param scale             resolution at which the background model runs (fraction of the input)
 * @param history           MOG2 frames of history (Zivkovic's T as a frame count)
 * @param varThreshold      MOG2 squared Mahalanobis distance for "matches the background"
 * @param detectShadows     MOG2 shadow detection (Prati et al.): shadows are marked and then dropped
 * @param learningRate      MOG2 learning rate, -1 = automatic (see bootstrapFrames)
 * @param bootstrapFrames   frames over which the automatic learning rate falls as 1/n before it is 1/history
 *                          (0 = MOG2's own rule, 1/min(2n, history))
 * @param openKernel        morphological opening diameter (removes speckle); 0 = off
 * @param closeKernel       morphological closing diameter (joins a body broken by similar colours); 0 = off
 * @param minArea           smallest contour area kept by the contour detector
 * @param minMotionFraction foreground fraction below which a frame is "no motion"
 * @param minHeightRatio    ground-plane: blobs shorter than this fraction of the expected person height are noise
 * @param splitWidthRatio   ground-plane: blobs wider than this many expected widths are split into people
 * @param stackHeightRatio  ground-plane: blobs taller than this many expected heights hold two people, one behind the other
 * @param mergeSlack        ground-plane: fragments are merged when their union fits this many expected sizes
 * @param snap              ground-plane: 0 = box as segmented, 1 = box of expected size at the foot point
 * @param hogHitThreshold   HOG: SVM margin a window needs (Dalal &amp; Triggs use 0)
 * @param hogPersonHeight   HOG: pixel height of a person inside the 64x128 window; crops are scaled to it
 * @param hogFootRow        HOG: row of the 128 px window on which the feet stand
 * @param hogStride         HOG: window step in pixels of the rescaled crop (8 = one cell; 4 localises better)
 * @param hogMargin         HOG: crop margin around a moving region, in expected person widths
 * @param hogMinConfirm     fusion: HOG score above which a HOG box stands without a matching blob
 * @param nmsIou            fusion: boxes overlapping more than this are one person
 * @param coverage          fusion: a blob box covered this much by HOG boxes is already explained by them
 * @param blobWeight        fusion: a blob box's confidence is its fill times this (HOG boxes score 0.5 to 1)
 * @param minFill           ground-plane: boxes with less foreground than this fraction are dropped
 * @param headProminence    ground-plane: how far (in person heights) a head must rise above the silhouette
 *                          between it and the next head to count as a separate person
 * @param opencvThreads     threads of OpenCV's own pool, process-wide (1: every call in its caller's thread)
 * @param trackerHighScore  score at or above which this detector's boxes enter the tracker's first stage (the
 *                          role tracker.high-score plays for det.txt boxes, whose scores mean something else)
 */
public record DetectorConfig(
        Method method,
        double scale,
        int history,
        double varThreshold,
        boolean detectShadows,
        double learningRate,
        int bootstrapFrames,
        int openKernel,
        int closeKernel,
        double minArea,
        double minMotionFraction,
        double minHeightRatio,
        double splitWidthRatio,
        double stackHeightRatio,
        double mergeSlack,
        double snap,
        double hogHitThreshold,
        double hogPersonHeight,
        double hogFootRow,
        int hogStride,
        double hogMargin,
        double hogMinConfirm,
        double nmsIou,
        double coverage,
        double blobWeight,
        double minFill,
        double headProminence,
        int opencvThreads,
        double trackerHighScore) {

    public enum Method { CONTOUR, GROUND_PLANE, FUSION }

    public static final String PREFIX = "detector.";

    public DetectorConfig {
        if (method == null) throw new ConfigException(PREFIX + "method", "is required; allowed contour, ground-plane, fusion");
        check("scale", scale, 0.25, 1);
        if (history < 1 || history > 100_000) throw new ConfigException(PREFIX + "mog2.history", history + " is out of range; allowed 1 to 100000");
        check("mog2.varThreshold", varThreshold, 1, 1000);
        if (!(learningRate == -1 || (learningRate >= 0 && learningRate <= 1))) {
            throw new ConfigException(PREFIX + "mog2.learningRate", learningRate + " is out of range; allowed -1 (automatic) or 0 to 1");
        }
        if (bootstrapFrames < 0 || bootstrapFrames > 100_000) throw new ConfigException(PREFIX + "mog2.bootstrapFrames", bootstrapFrames + " is out of range; allowed 0 to 100000");
        if (openKernel < 0 || openKernel > 31) throw new ConfigException(PREFIX + "morph.open", openKernel + " is out of range; allowed 0 to 31");
        if (closeKernel < 0 || closeKernel > 31) throw new ConfigException(PREFIX + "morph.close", closeKernel + " is out of range; allowed 0 to 31");
        check("contour.minArea", minArea, 0, 1e7);
        check("motion.minFraction", minMotionFraction, 0, 1);
        check("size.minHeightRatio", minHeightRatio, 0, 1);
        check("size.splitWidthRatio", splitWidthRatio, 1, 10);
        check("size.stackHeightRatio", stackHeightRatio, 1, 10);
        check("size.mergeSlack", mergeSlack, 1, 3);
        check("size.snap", snap, 0, 1);
        check("hog.hitThreshold", hogHitThreshold, -5, 5);
        check("hog.personHeight", hogPersonHeight, 48, 128);
        check("hog.footRow", hogFootRow, 64, 128);
        if (hogStride != 4 && hogStride != 8 && hogStride != 16) throw new ConfigException(PREFIX + "hog.stride", hogStride + " is not allowed; allowed 4, 8 or 16 (multiples of the 8 px block stride or half of it)");
        check("hog.margin", hogMargin, 0, 5);
        check("fusion.minHogScore", hogMinConfirm, -5, 10);
        check("fusion.nmsIou", nmsIou, 0.05, 1);
        check("fusion.coverage", coverage, 0, 1);
        check("blob.minFill", minFill, 0, 1);
        check("fusion.blobWeight", blobWeight, 0, 1);
        check("size.headProminence", headProminence, 0, 1);
        check("opencvThreads", opencvThreads, 0, 256);
        check("trackerHighScore", trackerHighScore, 0, 1);
    }

    private static void check(String key, double v, double min, double max) {
        if (!(v >= min && v <= max)) throw new ConfigException(PREFIX + key, v + " is out of range; allowed " + min + " to " + max);
    }

    public static DetectorConfig defaults() {
        return from(Settings.empty());
    }

    public static DetectorConfig from(Settings s) {
        return new DetectorConfig(
                s.getEnum(PREFIX + "method", Method.FUSION),
                s.getDouble(PREFIX + "scale", 1.0, 0.25, 1),
                s.getInt(PREFIX + "mog2.history", 500, 1, 100_000),
                s.getDouble(PREFIX + "mog2.varThreshold", 25, 1, 1000),
                s.getBoolean(PREFIX + "mog2.detectShadows", true),
                s.getDouble(PREFIX + "mog2.learningRate", -1, -1, 1),
                s.getInt(PREFIX + "mog2.bootstrapFrames", 0, 0, 100_000),
                s.getInt(PREFIX + "morph.open", 3, 0, 31),
                s.getInt(PREFIX + "morph.close", 7, 0, 31),
                s.getDouble(PREFIX + "contour.minArea", 200, 0, 1e7),
                s.getDouble(PREFIX + "motion.minFraction", 0.0005, 0, 1),
                s.getDouble(PREFIX + "size.minHeightRatio", 0.4, 0, 1),
                s.getDouble(PREFIX + "size.splitWidthRatio", 1.6, 1, 10),
                s.getDouble(PREFIX + "size.stackHeightRatio", 1.6, 1, 10),
                s.getDouble(PREFIX + "size.mergeSlack", 1.25, 1, 3),
                s.getDouble(PREFIX + "size.snap", 1.0, 0, 1),
                s.getDouble(PREFIX + "hog.hitThreshold", 0.0, -5, 5),
                s.getDouble(PREFIX + "hog.personHeight", 104, 48, 128),
                s.getDouble(PREFIX + "hog.footRow", 108, 64, 128),
                s.getInt(PREFIX + "hog.stride", 8, 4, 16),
                s.getDouble(PREFIX + "hog.margin", 1.0, 0, 5),
                s.getDouble(PREFIX + "fusion.minHogScore", 1.0, -5, 10),
                s.getDouble(PREFIX + "fusion.nmsIou", 0.4, 0.05, 1),
                s.getDouble(PREFIX + "fusion.coverage", 0.5, 0, 1),
                s.getDouble(PREFIX + "fusion.blobWeight", 0.5, 0, 1),
                s.getDouble(PREFIX + "blob.minFill", 0.2, 0, 1),
                s.getDouble(PREFIX + "size.headProminence", 1.0, 0, 1),
                s.getInt(PREFIX + "opencvThreads", 1, 0, 256),
                s.getDouble(PREFIX + "trackerHighScore", 0.7, 0, 1));
    }

    public DetectorConfig withMethod(Method m) {
        return new DetectorConfig(m, scale, history, varThreshold, detectShadows, learningRate, bootstrapFrames, openKernel, closeKernel,
                minArea, minMotionFraction, minHeightRatio, splitWidthRatio, stackHeightRatio, mergeSlack, snap,
                hogHitThreshold, hogPersonHeight, hogFootRow, hogStride, hogMargin, hogMinConfirm, nmsIou, coverage, blobWeight, minFill, headProminence, opencvThreads, trackerHighScore);
    }
}

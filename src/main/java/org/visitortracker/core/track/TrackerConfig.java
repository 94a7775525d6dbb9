package org.visitortracker.core.track;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.ColorHistogram;

/**
 * Settings of the tracking core, keys {@code tracker.*} (documented in agents.properties).
 * Durations are in seconds and turned into frames with the source's frame rate, so one setting
 * serves a 7 fps and a 30 fps camera.
 */
public record TrackerConfig(
        Method method,
        double similarityThreshold,
        double paperIouThreshold,
        double histogramAlpha,
        double iouThreshold,
        int minHits,
        double minHitsSeconds,
        int maxAge,
        double maxAgeSeconds,
        double minCoastSeconds,
        double highScore,
        boolean lowScoreStage,
        double lowIouThreshold,
        double lowScoreSizeNoise,
        double trackScoreMargin,
        double appearanceWeight,
        double searchSeconds,
        double searchGate,
        double searchGateGrowth,
        double searchSizeRatio,
        double searchAppearanceWeight,
        double searchReentrySimilarity,
        double kalmanPositionNoise,
        double kalmanVelocityNoise,
        double kalmanMeasurementNoise,
        double kalmanAspectNoise,
        double kalmanHeightFactor,
        boolean interpolate,
        double interpolateMaxGapSeconds,
        double smoothSeconds,
        AppearanceMeasure appearanceMeasure,
        double searchMinSimilarity,
        boolean searchYoungTracks,
        double searchJointGate) {

    public enum Method { VISITOR, PAPER }

    /**
     * How {@link VisitorTracker} compares two histograms (stage-1 cost, search cost, re-entry
     * threshold): OpenCV's HISTCMP_CORREL (the paper's eq. 1), or the Bhattacharyya coefficient
     * (Bhattacharyya 1943; the measure of colour-based trackers, Comaniciu et al. 2003, Perez et al. 2002,
     * and of SDALF). {@link PaperTracker} always uses the paper's correlation.
     */
    public enum AppearanceMeasure { CORRELATION, BHATTACHARYYA }

    public static final String PREFIX = "tracker.";

    public TrackerConfig {
        if (method == null) throw new ConfigException(PREFIX + "method", "must be visitor or paper");
        range("similarity-threshold", similarityThreshold, -1, 1);
        range("paper-iou-threshold", paperIouThreshold, 0, 1);
        if (!(histogramAlpha > 0 && histogramAlpha <= 1)) {
            throw new ConfigException(PREFIX + "histogram-alpha", histogramAlpha + " is out of range; allowed above 0 up to 1");
        }
        range("iou-threshold", iouThreshold, 0, 1);
        if (minHits < 1 || minHits > 100) throw new ConfigException(PREFIX + "min-hits", minHits + " is out of range; allowed 1 to 100");
        range("min-hits-seconds", minHitsSeconds, 0, 3600);
        if (maxAge < 0 || maxAge > 1000) throw new ConfigException(PREFIX + "max-age", maxAge + " is out of range; allowed 0 to 1000");
        range("max-age-seconds", maxAgeSeconds, 0, 3600);
        range("min-coast-seconds", minCoastSeconds, 0, 3600);
        if (minCoastSeconds > maxAgeSeconds) {
            throw new ConfigException(PREFIX + "min-coast-seconds", minCoastSeconds + " is out of range; allowed 0 to max-age-seconds (" + maxAgeSeconds + ")");
        }
        range("high-score", highScore, 0, 1);
        range("low-iou-threshold", lowIouThreshold, 0, 1);
        range("low-score-size-noise", lowScoreSizeNoise, 1, 10);
        range("track-score-margin", trackScoreMargin, 0, 1);
        range("appearance-weight", appearanceWeight, 0, 10);
        range("search-seconds", searchSeconds, 0, 3600);
        range("search-gate", searchGate, 0, 100);
        range("search-gate-growth", searchGateGrowth, 0, 100);
        range("search-size-ratio", searchSizeRatio, 1, 10);
        range("search-appearance-weight", searchAppearanceWeight, 0, 10);
        range("search-reentry-similarity", searchReentrySimilarity, -1, 1);
        if (!(kalmanPositionNoise > 0 && kalmanPositionNoise <= 10)) {
            throw new ConfigException(PREFIX + "kalman-position-noise", kalmanPositionNoise + " is out of range; allowed above 0 up to 10");
        }
        if (!(kalmanVelocityNoise > 0 && kalmanVelocityNoise <= 10)) {
            throw new ConfigException(PREFIX + "kalman-velocity-noise", kalmanVelocityNoise + " is out of range; allowed above 0 up to 10");
        }
        if (!(kalmanMeasurementNoise > 0 && kalmanMeasurementNoise <= 10)) {
            throw new ConfigException(PREFIX + "kalman-measurement-noise", kalmanMeasurementNoise + " is out of range; allowed above 0 up to 10");
        }
        if (!(kalmanAspectNoise > 0 && kalmanAspectNoise <= 10)) {
            throw new ConfigException(PREFIX + "kalman-aspect-noise", kalmanAspectNoise + " is out of range; allowed above 0 up to 10");
        }
        if (!(kalmanHeightFactor > 0 && kalmanHeightFactor <= 10)) {
            throw new ConfigException(PREFIX + "kalman-height-factor", kalmanHeightFactor + " is out of range; allowed above 0 up to 10");
        }
        range("interpolate-max-gap-seconds", interpolateMaxGapSeconds, 0, 3600);
        range("smooth-seconds", smoothSeconds, 0, 10);
        range("search-min-similarity", searchMinSimilarity, -1, 1);
        range("search-joint-gate", searchJointGate, 1, 2);
        if (appearanceMeasure == null) throw new ConfigException(PREFIX + "appearance-measure", "must be correlation or bhattacharyya");
    }

    /** Similarity of two histograms by {@link #appearanceMeasure()}: 1 = identical. */
    public double similarity(ColorHistogram a, ColorHistogram b) {
        return appearanceMeasure == AppearanceMeasure.BHATTACHARYYA ? a.bhattacharyya(b) : a.correlation(b);
    }

    private static void range(String key, double v, double min, double max) {
        if (!(v >= min && v <= max)) {
            throw new ConfigException(PREFIX + key, v + " is out of range; allowed " + min + " to " + max);
        }
    }

    /**
     * The same settings with another split between the first and the second association stage. The
     * split is a property of the detector's score scale (ByteTrack sets it per detector), so a pipeline
     * that feeds its own detector's boxes sets it from the detector's configuration.
     */
    public TrackerConfig withHighScore(double score) {
        return new TrackerConfig(method, similarityThreshold, paperIouThreshold, histogramAlpha, iouThreshold, minHits, minHitsSeconds,
                maxAge, maxAgeSeconds, minCoastSeconds, score, lowScoreStage, lowIouThreshold, lowScoreSizeNoise, trackScoreMargin, appearanceWeight, searchSeconds, searchGate, searchGateGrowth,
                searchSizeRatio, searchAppearanceWeight, searchReentrySimilarity, kalmanPositionNoise, kalmanVelocityNoise,
                kalmanMeasurementNoise, kalmanAspectNoise, kalmanHeightFactor, interpolate, interpolateMaxGapSeconds, smoothSeconds,
                appearanceMeasure, searchMinSimilarity, searchYoungTracks, searchJointGate);
    }

    public static TrackerConfig defaults() {
        return from(Settings.empty());
    }

    public static TrackerConfig from(Settings s) {
        return new TrackerConfig(
                s.getEnum(PREFIX + "method", Method.VISITOR),
                s.getDouble(PREFIX + "similarity-threshold", 0.8, -1, 1),
                s.getDouble(PREFIX + "paper-iou-threshold", 0.3, 0, 1),
                s.getDouble(PREFIX + "histogram-alpha", 0.3, 0, 1),
                s.getDouble(PREFIX + "iou-threshold", 0.3, 0, 1),
                s.getInt(PREFIX + "min-hits", 3, 1, 100),
                s.getDouble(PREFIX + "min-hits-seconds", 0.43, 0, 3600),
                s.getInt(PREFIX + "max-age", 3, 0, 1000),
                s.getDouble(PREFIX + "max-age-seconds", 0.43, 0, 3600),
                s.getDouble(PREFIX + "min-coast-seconds", 0.13, 0, 3600),
                s.getDouble(PREFIX + "high-score", 0.9, 0, 1),
                s.getBoolean(PREFIX + "low-score-stage", true),
                s.getDouble(PREFIX + "low-iou-threshold", 0.3, 0, 1),
                s.getDouble(PREFIX + "low-score-size-noise", 1.5, 1, 10),
                s.getDouble(PREFIX + "track-score-margin", 0.1, 0, 1),
                s.getDouble(PREFIX + "appearance-weight", 1.0, 0, 10),
                s.getDouble(PREFIX + "search-seconds", 2, 0, 3600),
                s.getDouble(PREFIX + "search-gate", 1.0, 0, 100),
                s.getDouble(PREFIX + "search-gate-growth", 0.1, 0, 100),
                s.getDouble(PREFIX + "search-size-ratio", 1.5, 1, 10),
                s.getDouble(PREFIX + "search-appearance-weight", 1.0, 0, 10),
                s.getDouble(PREFIX + "search-reentry-similarity", 0.9, -1, 1),
                s.getDouble(PREFIX + "kalman-position-noise", 0.025, 0, 10),
                s.getDouble(PREFIX + "kalman-velocity-noise", 1.0 / 160, 0, 10),
                s.getDouble(PREFIX + "kalman-measurement-noise", 0.0375, 0, 10),
                s.getDouble(PREFIX + "kalman-aspect-noise", 0.02, 0, 10),
                s.getDouble(PREFIX + "kalman-height-factor", 0.3, 0, 10),
                s.getBoolean(PREFIX + "interpolate", false),
                s.getDouble(PREFIX + "interpolate-max-gap-seconds", 1, 0, 3600),
                s.getDouble(PREFIX + "smooth-seconds", 0.2, 0, 10),
                s.getEnum(PREFIX + "appearance-measure", AppearanceMeasure.BHATTACHARYYA),
                s.getDouble(PREFIX + "search-min-similarity", 0.5, -1, 1),
                s.getBoolean(PREFIX + "search-young-tracks", true),
                s.getDouble(PREFIX + "search-joint-gate", 1.5, 1, 2));
    }

    /**
     * Frames a visitor coasts at {@code frameRate}: {@code max-age} frames, but never longer than
     * {@code max-age-seconds} (and at least one frame while {@code max-age} is at least one), and never
     * shorter than {@code min-coast-seconds}. A miss of the detector lasts a frame or two whatever the
     * frame rate, which is why coasting is counted in frames; but a prediction drifts with time, and at a
     * low frame rate three frames are a long extrapolation. The cap is the longest coast the MOT15
     * sequences validated (3 frames at 7 fps); subsampled copies of them show that longer coasts lose
     * identities (docs/tracker.md, "Frame rates below the tuning data's"). The floor is for the other end:
     * where two people cross, the one behind is hidden for a time, not for a number of frames, and at
     * 25-30 fps three frames (0.10-0.12 s) end the coast before the TUD crossings release the hidden
     * person (4 frames there; docs/tracker.md, "A floor on coasting (session 6)"). {@code max-age} 0
     * (no coasting) is kept.
     */
    public int coastFrames(double frameRate) {
        if (maxAge == 0) return 0;
        int longest = Math.max(1, framesWithin(maxAgeSeconds, frameRate));
        return Math.min(Math.max(maxAge, framesCovering(minCoastSeconds, frameRate)), longest);
    }

    /**
     * Hits a track needs at {@code frameRate} to be confirmed: {@code min-hits}, but no more than fit in
     * {@code min-hits-seconds}, and never fewer than two (one box is no evidence of a track) unless
     * {@code min-hits} itself is lower. At a low frame rate three hits keep a new visitor unwritten for
     * over a second; the cap is again the longest wait the MOT15 sequences validated (3 hits at 7 fps).
     */
    public int confirmationHits(double frameRate) {
        return Math.min(minHits, Math.max(2, framesWithin(minHitsSeconds, frameRate)));
    }

    /** Whole frames that fit in {@code seconds}; the epsilon keeps e.g. 3/7 s at 7 fps at 3 frames. */
    static int framesWithin(double seconds, double frameRate) {
        return (int) Math.floor(seconds * frameRate + 1e-9);
    }

    /** Fewest whole frames that last {@code seconds}; the epsilon keeps e.g. 0.4 s at 10 fps at 4 frames. */
    static int framesCovering(double seconds, double frameRate) {
        return (int) Math.ceil(seconds * frameRate - 1e-9);
    }

    /** A duration in frames at {@code frameRate}, at least 0. */
    public static int frames(double seconds, double frameRate) {
        return (int) Math.round(seconds * frameRate);
    }
}

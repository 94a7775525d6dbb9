package org.visitortracker.pipeline;

import org.visitortracker.core.analysis.BehaviourPredictor;
import org.visitortracker.core.analysis.DepthEstimator;
import org.visitortracker.core.analysis.DirectionEstimator;
import org.visitortracker.core.analysis.GroundProjection;
import org.visitortracker.core.analysis.SpeedEstimator;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.core.track.LostVisitorSearch;
import org.visitortracker.core.track.MultiObjectTracker;

import java.util.List;

/**
 * Builds the core objects of one run from its configuration. The agents and the single-thread runner
 * take every core object from here, so both compute the same thing.
 */
public interface PipelineFactory {
    String sequenceName();

    double frameRate();

    int width();

    int height();

    /** Frames to process: the sequence length, or fewer with --max-frames; 0 = until the stream ends. */
    int maxFrames();

    /** Null when tracking runs on det.txt boxes alone, with no pixels. */
    Stages.FrameReader openFrames();

    Stages.MotionStage newMotionStage();

    Stages.ObjectStage newObjectStage();

    Stages.AppearanceStage newAppearanceStage();

    MultiObjectTracker newTracker();

    /**
     * The complete result from every line written: the offline refinement when the configuration asks for
     * it ({@code tracker.interpolate}), else the lines as they are. The agents' tracking role calls it at the
     * end; {@link MultiObjectTracker#finish(List)} depends only on the lines and the settings, so a fresh
     * tracker of the same configuration gives what the one-thread run's tracker gives.
     */
    default List<TrackedObject> refine(List<TrackedObject> written) {
        return newTracker().finish(written);
    }

    LostVisitorSearch newSearch();

    /** Null without a ground-plane calibration. */
    GroundProjection groundProjection();

    AnalysisConfig analysis();

    /** The effective configuration, as text for the runs table. */
    String describe();

    default SpeedEstimator newSpeedEstimator() {
        AnalysisConfig a = analysis();
        // Without a ground plane speeds are in pixels per second, with a limit of their own.
        double limit = groundProjection() != null ? a.speedLimit() : a.speedLimitPixels();
        int sustain = (int) Math.max(1, Math.round(a.speedAlarmSeconds() * frameRate()));
        return new SpeedEstimator(frameRate(), a.kinematicsWindow(), limit, a.speedRearmRatio(), sustain);
    }

    default DirectionEstimator newDirectionEstimator() {
        AnalysisConfig a = analysis();
        return new DirectionEstimator(a.kinematicsWindow(), a.directionMinSpeed());
    }

    default DepthEstimator newDepthEstimator() {
        AnalysisConfig a = analysis();
        return new DepthEstimator(a.cameraHeight(), a.cameraTiltDegrees(), a.focalPixels(), height() / 2.0,
                a.cameraGroundX(), a.cameraGroundY());
    }

    default BehaviourPredictor newPredictor() {
        AnalysisConfig a = analysis();
        return new BehaviourPredictor(a.predictionWindow(), a.predictionHorizon(), a.predictionDamping());
    }
}

package org.visitortracker.pipeline;

import org.opencv.core.Mat;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;

import java.util.List;

/**
 * The per-frame stages that the agents split between them and the single-thread runner calls in a
 * row. Each wraps a core class; {@link PipelineFactory} builds them from the configuration.
 */
public final class Stages {
    private Stages() {}

    /** Frames from a file, an image folder or a camera. */
    public interface FrameReader extends AutoCloseable {
        /** Reads the next frame into {@code into}; false at the end of the stream. */
        boolean next(Mat into);

        int reconnects();

        @Override
        void close();
    }

    /** Motion-detection agent: the background model. */
    public interface MotionStage extends AutoCloseable {
        FrameData process(int frame, Mat bgr);

        @Override
        void close();
    }

    /** Control agent: moving objects of a frame (from the mask and pixels, or from a det.txt). */
    public interface ObjectStage extends AutoCloseable {
        List<Detection> detect(FrameData frame);

        @Override
        default void close() {}
    }

    /** Histogram agent: one colour histogram per object (null entries where there are no pixels). */
    public interface AppearanceStage {
        List<ColorHistogram> histograms(FrameData frame, List<Detection> detections);
    }
}

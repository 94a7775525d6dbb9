package org.visitortracker.core.detect;

import org.opencv.core.Mat;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;

import java.util.List;

/**
 * The control agent's core: people's boxes from a frame and its foreground mask (the motion agent's
 * {@link BackgroundModel} output). Stateless across frames, so it may run in another container than the
 * background model.
 */
public interface ObjectDetector extends AutoCloseable {

    /**
     * @param frameBgr the 8-bit BGR frame (used by detectors that look at pixels, e.g. HOG)
     * @param mask     its binary foreground mask (0/255, CV_8UC1, same size)
     */
    List<Detection> detect(int frame, Mat frameBgr, Mat mask);

    /**
     * As {@link #detect(int, Mat, Mat)}, also looking where people were last seen ({@code hints}, e.g. the
     * tracker's boxes of the previous frame): a visitor who stands still fades from the foreground mask within
     * seconds, but is still there. Detectors that only read the mask ignore the hints.
     */
    default List<Detection> detect(int frame, Mat frameBgr, Mat mask, List<BoundingBox> hints) {
        return detect(frame, frameBgr, mask);
    }

    @Override
    default void close() {}
}

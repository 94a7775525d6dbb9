package org.visitortracker.core.detect;

import org.opencv.core.Mat;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;

import java.util.List;

/** Frames in, people's boxes out: the motion-detection and control agents' work for one camera. */
public interface PersonDetector extends AutoCloseable {

    /** Detections in one 8-bit BGR frame; frames must be fed in order (the background model learns). */
    List<Detection> detect(int frame, Mat frameBgr);

    /** As {@link #detect(int, Mat)}, also looking at where people were last seen (see {@link ObjectDetector}). */
    List<Detection> detect(int frame, Mat frameBgr, List<BoundingBox> hints);

    /** The foreground mask of the last frame (owned by the detector). */
    Mat lastMask();

    /** Foreground fraction of the last frame. */
    double motionFraction();

    @Override
    void close();
}

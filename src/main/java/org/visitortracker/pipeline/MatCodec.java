package org.visitortracker.pipeline;

import org.opencv.core.CvType;
import org.opencv.core.Mat;

/** Converts OpenCV {@link Mat}s to and from the plain bytes of {@link FrameData}: the OpenCV edge of the core. */
public final class MatCodec {
    private MatCodec() {}

    public static byte[] bytes(Mat m) {
        Mat c = m.isContinuous() ? m : m.clone();
        byte[] b = new byte[(int) (c.total() * c.channels())];
        c.get(0, 0, b);
        return b;
    }

    public static Mat bgr(FrameData f) {
        Mat m = new Mat(f.height(), f.width(), CvType.CV_8UC3);
        m.put(0, 0, f.bgr());
        return m;
    }

    public static Mat mask(FrameData f) {
        Mat m = new Mat(f.height(), f.width(), CvType.CV_8UC1);
        m.put(0, 0, f.mask());
        return m;
    }
}

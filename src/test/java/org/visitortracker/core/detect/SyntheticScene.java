package org.visitortracker.core.detect;

import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Point;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;
import org.visitortracker.cv.OpenCv;

/** Deterministic synthetic video: a textured background, camera noise, and rectangles drawn on it. */
final class SyntheticScene {
    static {
        OpenCv.load(); // before any Mat field is created
    }

    final int width, height;
    private final Mat background;
    private final Mat noise = new Mat();

    SyntheticScene(int width, int height, long seed) {
        OpenCv.load();
        this.width = width;
        this.height = height;
        Core.setRNGSeed((int) seed);
        background = new Mat(height, width, CvType.CV_8UC3);
        Core.randu(background, 60, 200);
        Imgproc.GaussianBlur(background, background, new org.opencv.core.Size(9, 9), 3);
    }

    /** The background plus Gaussian noise of sigma 2 (seeded through OpenCV's RNG). */
    Mat frame() {
        Mat f = background.clone();
        noise.create(height, width, CvType.CV_16SC3);
        Core.randn(noise, 0, 2);
        Mat f16 = new Mat();
        f.convertTo(f16, CvType.CV_16SC3);
        Core.add(f16, noise, f16);
        f16.convertTo(f, CvType.CV_8UC3);
        f16.release();
        return f;
    }

    static void person(Mat frame, Rect r, Scalar bgr) {
        Imgproc.rectangle(frame, new Point(r.x, r.y), new Point(r.x + r.width - 1, r.y + r.height - 1), bgr, -1);
    }

    /** Darkens a region as a cast shadow does: same colour, about half the brightness. */
    static void shadow(Mat frame, Rect r) {
        Mat sub = frame.submat(r);
        sub.convertTo(sub, -1, 0.6, 0);
        sub.release();
    }
}

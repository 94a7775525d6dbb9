package org.visitortracker.core.detect;

import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.opencv.video.BackgroundSubtractorMOG2;
import org.opencv.video.Video;
import org.visitortracker.cv.OpenCv;

/**
 * The motion-detection agent's core: adaptive Gaussian-mixture background subtraction, OpenCV's MOG2
 * (Z. Zivkovic, "Improved adaptive Gaussian mixture model for background subtraction", ICPR 2004;
 * Z. Zivkovic and F. van der Heijden, "Efficient adaptive density estimation per image pixel for the task
 * of background subtraction", Pattern Recognition Letters 2006). MOG2 marks shadow pixels 127 and moving
 * pixels 255; shadows are thresholded away here (a shadow is not a visitor and makes boxes too wide),
 * then an opening removes speckle and a closing joins body parts. Optionally runs at a reduced
 * resolution for speed; the returned mask always has the input's size.
 * Not thread safe: one instance per camera.
 */
public final class BackgroundModel implements AutoCloseable {
    static {
        OpenCv.load(); // before any Mat field is created
    }

    private final DetectorConfig cfg;
    private final BackgroundSubtractorMOG2 mog2;
    private final Mat small = new Mat(), raw = new Mat(), bin = new Mat(), out = new Mat();
    private final Mat openK, closeK;
    private double motionFraction;
    private long frames;

    public BackgroundModel(DetectorConfig cfg) {
        OpenCv.load();
        this.cfg = cfg;
        this.mog2 = Video.createBackgroundSubtractorMOG2(cfg.history(), cfg.varThreshold(), cfg.detectShadows());
        this.openK = kernel(cfg.openKernel() * cfg.scale());
        this.closeK = kernel(cfg.closeKernel() * cfg.scale());
    }

    private static Mat kernel(double diameter) {
        int d = (int) Math.round(diameter);
        if (d < 2) return null;
        return Imgproc.getStructuringElement(Imgproc.MORPH_ELLIPSE, new Size(d, d));
    }

    /**
     * Feeds one frame (8-bit BGR) and returns the binary foreground mask (0 or 255, CV_8UC1, same size as
     * the frame). The returned Mat is owned by this model and overwritten by the next call.
     */
    public Mat apply(Mat frameBgr) {
        if (frameBgr.empty()) throw new IllegalArgumentException("empty frame");
        Mat in = frameBgr;
        if (cfg.scale() < 1) {
            Imgproc.resize(frameBgr, small, new Size(), cfg.scale(), cfg.scale(), Imgproc.INTER_AREA);
            in = small;
        }
        mog2.apply(in, raw, learningRate());
        // 255 = foreground, 127 = shadow: keep only the foreground
        Imgproc.threshold(raw, bin, 200, 255, Imgproc.THRESH_BINARY);
        if (openK != null) Imgproc.morphologyEx(bin, bin, Imgproc.MORPH_OPEN, openK);
        if (closeK != null) Imgproc.morphologyEx(bin, bin, Imgproc.MORPH_CLOSE, closeK);
        motionFraction = Core.countNonZero(bin) / (double) (bin.rows() * bin.cols());
        frames++;
        if (cfg.scale() < 1) {
            Imgproc.resize(bin, out, frameBgr.size(), 0, 0, Imgproc.INTER_NEAREST);
            return out;
        }
        bin.copyTo(out);
        return out;
    }

    /**
     * MOG2's automatic rate is 1/min(2n, history): after 50 frames it still forgets at 1/100 a frame and a visitor
     * who stops for a few seconds melts into the background. The rate falls as 1/n only over the bootstrap
     * frames (enough to learn a background behind the people of the first frame) and is 1/history after.
     */
    double learningRate() {
        if (cfg.learningRate() >= 0) return cfg.learningRate();
        if (cfg.bootstrapFrames() == 0) return -1; // MOG2's own: 1/min(2n, history)
        long n = frames + 1;
        if (n <= cfg.bootstrapFrames()) return 1.0 / n;
        return 1.0 / cfg.history();
    }

    /** Fraction of the last frame's pixels that are foreground (after shadow removal and morphology). */
    public double motionFraction() {
        return motionFraction;
    }

    /** The agent's cheap test: is anything moving in the last frame? */
    public boolean hasMotion() {
        return motionFraction >= cfg.minMotionFraction();
    }

    public long framesSeen() {
        return frames;
    }

    /** The current background image (BGR), for display. */
    public Mat background() {
        Mat bg = new Mat();
        mog2.getBackgroundImage(bg);
        return bg;
    }

    @Override
    public void close() {
        small.release(); raw.release(); bin.release(); out.release();
        if (openK != null) openK.release();
        if (closeK != null) closeK.release();
    }

    static Mat emptyMask(int rows, int cols) {
        return Mat.zeros(rows, cols, CvType.CV_8UC1);
    }
}

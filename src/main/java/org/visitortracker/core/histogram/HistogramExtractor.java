package org.visitortracker.core.histogram;

import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfFloat;
import org.opencv.core.MatOfInt;
import org.opencv.core.Rect;
import org.opencv.imgproc.Imgproc;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.cv.OpenCv;

import java.util.ArrayList;
import java.util.List;

/**
 * The histogram agent's core, as in the paper: a hue-saturation histogram of an object's pixels
 * (OpenCV's {@code calcHist} over HSV channels 0 and 1, as in OpenCV's histogram-comparison tutorial;
 * value is left out so that a visitor walking from sun into shade keeps their colours), normalised to sum 1.
 * Correlation is scale invariant, so the normalisation only makes histograms of boxes of different sizes
 * blendable. Bins are hue-major, then saturation, matching {@link ColorHistogram}.
 */
public final class HistogramExtractor implements AutoCloseable {
    static {
        OpenCv.load(); // before any Mat field is created
    }

    private final HistogramConfig cfg;
    private final Mat hsv = new Mat(), hist = new Mat();
    private final MatOfInt channels = new MatOfInt(0, 1);
    private final MatOfInt sizes;
    private final MatOfFloat ranges = new MatOfFloat(0f, 180f, 0f, 256f);

    public HistogramExtractor(HistogramConfig cfg) {
        OpenCv.load();
        this.cfg = cfg;
        this.sizes = new MatOfInt(cfg.hueBins(), cfg.saturationBins());
    }

    /** One histogram per detection (null where the box has no pixels in the frame); converts the frame once. */
    public List<ColorHistogram> extractAll(Mat frameBgr, List<Detection> detections, Mat mask) {
        List<ColorHistogram> out = new ArrayList<>(detections.size());
        if (detections.isEmpty()) return out;
        Imgproc.cvtColor(frameBgr, hsv, Imgproc.COLOR_BGR2HSV);
        for (Detection d : detections) out.add(fromHsv(hsv, d.box(), mask));
        return out;
    }

    /** Histogram of one box of a BGR frame, or null if the box has no pixels in the frame. */
    public ColorHistogram extract(Mat frameBgr, BoundingBox box, Mat mask) {
        Rect r = rect(box, frameBgr.cols(), frameBgr.rows());
        if (r == null) return null;
        Mat crop = frameBgr.submat(r);
        Mat cropHsv = new Mat();
        Imgproc.cvtColor(crop, cropHsv, Imgproc.COLOR_BGR2HSV);
        crop.release();
        Mat m = mask == null ? null : mask.submat(r);
        ColorHistogram h = histogram(cropHsv, m);
        cropHsv.release();
        if (m != null) m.release();
        return h;
    }

    private ColorHistogram fromHsv(Mat fullHsv, BoundingBox box, Mat mask) {
        Rect r = rect(box, fullHsv.cols(), fullHsv.rows());
        if (r == null) return null;
        Mat crop = fullHsv.submat(r);
        Mat m = mask == null ? null : mask.submat(r);
        ColorHistogram h = histogram(crop, m);
        crop.release();
        if (m != null) m.release();
        return h;
    }

    private Rect rect(BoundingBox box, int cols, int rows) {
        double cut = cfg.shrink() * box.width();
        BoundingBox c = new BoundingBox(box.x() + cut, box.y(), Math.max(0, box.width() - 2 * cut), box.height()).clip(cols, rows);
        int x0 = (int) Math.floor(c.x()), y0 = (int) Math.floor(c.y());
        int x1 = (int) Math.ceil(c.right()), y1 = (int) Math.ceil(c.bottom());
        x1 = Math.min(x1, cols);
        y1 = Math.min(y1, rows);
        if (x1 - x0 < 1 || y1 - y0 < 1) return null;
        return new Rect(x0, y0, x1 - x0, y1 - y0);
    }

    /** Normalised H-S histogram of an HSV image, counting only mask pixels when enough of them are set. */
    ColorHistogram histogram(Mat hsvImage, Mat mask) {
        Mat useMask = new Mat();
        if (cfg.useMask() && mask != null && !mask.empty()
                && Core.countNonZero(mask) >= cfg.minMaskFraction() * mask.rows() * mask.cols() && Core.countNonZero(mask) > 0) {
            useMask = mask;
        }
        Imgproc.calcHist(List.of(hsvImage), channels, useMask, hist, sizes, ranges, false);
        Core.normalize(hist, hist, 1, 0, Core.NORM_L1);
        Mat flat = hist.reshape(1, 1);
        float[] bins = new float[cfg.hueBins() * cfg.saturationBins()];
        if (flat.type() != CvType.CV_32F) flat.convertTo(flat, CvType.CV_32F);
        flat.get(0, 0, bins);
        return new ColorHistogram(bins);
    }

    @Override
    public void close() {
        hsv.release(); hist.release(); channels.release(); sizes.release(); ranges.release();
    }
}

package org.visitortracker.core.histogram;

import org.opencv.core.Mat;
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
 * <p>Departure from the paper ({@code histogram.parts}, default 2): a body-part descriptor, the torso's and the
 * legs' histograms concatenated, each summing to 1/2, as the part-based colour descriptors of person
 * re-identification (SDALF, Farenzena et al., CVPR 2010), here with a fixed split at body proportions
 * instead of SDALF's symmetry axes and with the head left out. Someone in a dark coat and light trousers
 * then differs from someone in a light coat and dark trousers, whom one whole-box histogram cannot tell
 * apart. With {@code parts = 1} it is the paper's whole-box histogram.
 */
public final class HistogramExtractor implements AutoCloseable {
    static {
        OpenCv.load(); // before any Mat field is created
    }

    private final HistogramConfig cfg;
    private final Mat hsv = new Mat();

    public HistogramExtractor(HistogramConfig cfg) {
        OpenCv.load();
        this.cfg = cfg;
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

    /**
     * Normalised histogram of an HSV image: per part (the whole box, or torso and legs) hue x saturation
     * bins; each part sums to 1 / parts. A part counts only
     * its mask pixels when at least {@code minMaskFraction} of it is foreground, else all its pixels.
     * Bin edges are calcHist's (floor(v * bins / range), clamped), so with one part this is OpenCV's
     * H-S histogram of the tutorial.
     */
    ColorHistogram histogram(Mat hsvImage, Mat mask) {
        int rows = hsvImage.rows(), cols = hsvImage.cols();
        byte[] px = new byte[rows * cols * 3];
        copy(hsvImage, px, 3);
        byte[] m = null;
        if (cfg.useMask() && mask != null && !mask.empty()) {
            m = new byte[rows * cols];
            copy(mask, m, 1);
        }
        int per = cfg.binsPerPart();
        float[] bins = new float[cfg.parts() * per];
        int[][] bands = cfg.parts() == 1 ? new int[][] {{0, rows}}
                : new int[][] {{band(cfg.headFraction(), rows), band(cfg.legsFrom(), rows)}, {band(cfg.legsFrom(), rows), rows}};
        for (int p = 0; p < bands.length; p++) {
            int r0 = bands[p][0], r1 = Math.max(bands[p][1], r0 + 1);
            if (r1 > rows) { r0 = Math.max(0, rows - 1); r1 = rows; }
            int fg = 0;
            if (m != null) for (int i = r0 * cols; i < r1 * cols; i++) if (m[i] != 0) fg++;
            boolean masked = m != null && fg > 0 && fg >= cfg.minMaskFraction() * (r1 - r0) * cols;
            double[] count = new double[per];
            double total = 0;
            for (int i = r0 * cols; i < r1 * cols; i++) {
                if (masked && m[i] == 0) continue;
                int h = px[3 * i] & 0xff, s = px[3 * i + 1] & 0xff;
                count[HUE[cfg.hueBins()][h] * cfg.saturationBins() + SATURATION[cfg.saturationBins()][s]]++;
                total++;
            }
            if (total == 0) continue;
            double scale = 1.0 / (total * bands.length);
            for (int b = 0; b < per; b++) bins[p * per + b] = (float) (count[b] * scale);
        }
        return new ColorHistogram(bins);
    }

    private static int band(double fraction, int rows) {
        return (int) Math.round(fraction * rows);
    }

    private static void copy(Mat m, byte[] out, int channels) {
        if (m.isContinuous()) {
            m.get(0, 0, out);
            return;
        }
        byte[] row = new byte[m.cols() * channels];
        for (int r = 0; r < m.rows(); r++) {
            m.get(r, 0, row);
            System.arraycopy(row, 0, out, r * row.length, row.length);
        }
    }

    /** calcHist's uniform 8-bit bin lookup, floor(v * bins / (high - low)) clamped: [bins][v]. */
    private static final int[][] HUE = lookup(180), SATURATION = lookup(256);

    private static int[][] lookup(int range) {
        int[][] t = new int[Math.min(range, 256) + 1][];
        for (int n = 1; n < t.length; n++) {
            t[n] = new int[256];
            double a = n / (double) range;
            for (int v = 0; v < 256; v++) t[n][v] = Math.max(0, Math.min(n - 1, (int) Math.floor(v * a)));
        }
        return t;
    }

    @Override
    public void close() {
        hsv.release();
    }
}

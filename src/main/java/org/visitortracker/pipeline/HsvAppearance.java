package org.visitortracker.pipeline;

import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.MatOfFloat;
import org.opencv.core.MatOfInt;
import org.opencv.core.Rect;
import org.opencv.imgproc.Imgproc;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The histogram agent's appearance model, as in the paper: a hue-saturation histogram of each object
 * (value is left out, so a visitor walking from sun into the shade of a column keeps their colours).
 * Only the object's moving pixels count when a foreground mask is given: the pavement inside a box would
 * otherwise make every visitor look alike.
 */
public final class HsvAppearance implements Stages.AppearanceStage {
    private final int hueBins;
    private final int satBins;
    private final boolean useMask;

    public HsvAppearance(int hueBins, int satBins, boolean useMask) {
        this.hueBins = hueBins;
        this.satBins = satBins;
        this.useMask = useMask;
    }

    @Override
    public List<ColorHistogram> histograms(FrameData frame, List<Detection> detections) {
        if (!frame.hasPixels()) return null;
        Mat bgr = MatCodec.bgr(frame);
        Mat mask = useMask && frame.mask() != null ? MatCodec.mask(frame) : null;
        List<ColorHistogram> out = new ArrayList<>(detections.size());
        for (Detection d : detections) out.add(histogram(bgr, mask, d.box()));
        return out;
    }

    public ColorHistogram histogram(Mat bgr, Mat mask, BoundingBox box) {
        BoundingBox c = box.clip(bgr.cols(), bgr.rows());
        int x = (int) Math.floor(c.x()), y = (int) Math.floor(c.y());
        int w = (int) Math.ceil(c.right()) - x, h = (int) Math.ceil(c.bottom()) - y;
        if (w <= 0 || h <= 0) return null;
        Rect r = new Rect(x, y, Math.min(w, bgr.cols() - x), Math.min(h, bgr.rows() - y));
        Mat hsv = new Mat();
        Imgproc.cvtColor(bgr.submat(r), hsv, Imgproc.COLOR_BGR2HSV);
        Mat m = mask == null ? new Mat() : mask.submat(r);
        if (mask != null && Core.countNonZero(m) < 10) m = new Mat(); // too few moving pixels: use the whole box
        Mat hist = new Mat();
        Imgproc.calcHist(List.of(hsv), new MatOfInt(0, 1), m, hist, new MatOfInt(hueBins, satBins),
                new MatOfFloat(0, 180, 0, 256));
        Core.normalize(hist, hist, 1, 0, Core.NORM_L1);
        float[] bins = new float[hueBins * satBins];
        hist.get(0, 0, bins);
        if (Arrays.equals(bins, new float[bins.length])) return null;
        return new ColorHistogram(bins);
    }
}

package org.visitortracker.core.detect;

import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.MatOfDouble;
import org.opencv.core.MatOfRect;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.HOGDescriptor;
import org.visitortracker.core.geometry.PersonSizeModel;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;
import org.visitortracker.cv.OpenCv;

import java.util.ArrayList;
import java.util.List;

/**
 * Histograms of Oriented Gradients people detector (N. Dalal and B. Triggs, "Histograms of oriented gradients
 * for human detection", CVPR 2005; OpenCV's default 64x128 people SVM) run only where something moves.
 * Each moving region is cropped with a margin and rescaled so that a person standing at its foot point is
 * {@code hogPersonHeight} pixels tall, the size the SVM was trained at (96 px inside the 128 px window), so a
 * few pyramid levels suffice instead of the whole frame at every scale: that is where the speed comes from.
 * A window's box is turned into a person box through its foot point ({@code hogFootRow}: the training
 * windows have about 16 px of margin below the feet, row 112 of 128; where annotators put the foot line
 * differs a little) and the expected size there.
 */
public final class HogRegionDetector implements AutoCloseable {
    static {
        OpenCv.load(); // before any Mat field is created
    }

    private static final double WIN_H = 128;
    private final DetectorConfig cfg;
    private final PersonSizeModel size;
    private final HOGDescriptor hog;
    private final Mat crop = new Mat(), scaled = new Mat(), padded = new Mat();

    public HogRegionDetector(DetectorConfig cfg, PersonSizeModel size) {
        OpenCv.load();
        this.cfg = cfg;
        this.size = size;
        this.hog = new HOGDescriptor();
        hog.setSVMDetector(HOGDescriptor.getDefaultPeopleDetector());
    }

    /** HOG detections inside the given regions of interest (boxes in frame pixels). */
    public List<Detection> detect(int frame, Mat bgr, List<BoundingBox> regions) {
        List<Detection> out = new ArrayList<>();
        List<BoundingBox> rois = new ArrayList<>();
        List<Double> scales = new ArrayList<>();
        for (BoundingBox region : regions) {
            double fx = region.footX(), fy = region.footY();
            double we = size.expectedWidth(fx, fy), he = size.expectedHeight(fx, fy);
            if (!(he > 8)) continue;
            double m = cfg.hogMargin() * we;
            // at least one person's height above the feet: the segmented blob may be legs only
            double top = Math.min(region.y(), fy - he) - 0.25 * he;
            BoundingBox roi = BoundingBox.fromCorners(region.x() - m, top, region.right() + m, fy + 0.3 * he)
                    .clip(bgr.cols(), bgr.rows());
            if (roi.width() < 4 || roi.height() < 4) continue;
            rois.add(roi);
            scales.add(cfg.hogPersonHeight() / he);
        }
        mergeOverlapping(rois, scales);
        for (int ri = 0; ri < rois.size(); ri++) {
            BoundingBox roi = rois.get(ri);
            Rect r = new Rect((int) roi.x(), (int) roi.y(), (int) roi.width(), (int) roi.height());
            double s = scales.get(ri);
            Mat sub = bgr.submat(r);
            Imgproc.resize(sub, scaled, new Size(), s, s, s < 1 ? Imgproc.INTER_AREA : Imgproc.INTER_LINEAR);
            sub.release();
            int padX = Math.max(0, (64 - scaled.cols() + 1) / 2) + 8, padY = Math.max(0, (128 - scaled.rows() + 1) / 2) + 8;
            Core.copyMakeBorder(scaled, padded, padY, padY, padX, padX, Core.BORDER_REPLICATE, new Scalar(0));
            MatOfRect found = new MatOfRect();
            MatOfDouble weights = new MatOfDouble();
            hog.detectMultiScale(padded, found, weights, cfg.hogHitThreshold(), new Size(cfg.hogStride(), cfg.hogStride()), new Size(0, 0), 1.05, 2, false);
            Rect[] rects = found.toArray();
            double[] w = weights.empty() ? new double[rects.length] : weights.toArray();
            for (int i = 0; i < rects.length; i++) {
                Rect q = rects[i];
                double k = q.height / WIN_H;
                double footX = (q.x + q.width / 2.0 - padX) / s + r.x;
                double footY = (q.y + cfg.hogFootRow() * k - padY) / s + r.y;
                double ew = size.expectedWidth(footX, footY), eh = size.expectedHeight(footX, footY);
                if (!(eh > 1)) continue;
                // the pyramid may find a person of another size; keep the found size, centred on the foot
                double a = cfg.snap();
                double ph = a * eh + (1 - a) * (96 * k / s), pw = a * ew + (1 - a) * (ew * (96 * k / s) / eh);
                out.add(new Detection(frame, BoundingBox.fromFoot(footX, footY, pw, ph), w[i]));
            }
            found.release();
            weights.release();
        }
        return out;
    }

    /**
     * Overlapping crops of people at about the same distance (scales within 25 %) are scanned once, as their
     * union: a person between two crops is then seen whole (measured: P 0.924 -> 0.926, R 0.881 -> 0.883),
     * and groups and hints on top of blobs do not pay HOG twice. The union takes the larger upscaling,
     * since the pyramid finds people larger than the target height but never smaller.
     */
    static void mergeOverlapping(List<BoundingBox> rois, List<Double> scales) {
        boolean merged = true;
        while (merged) {
            merged = false;
            outer:
            for (int i = 0; i < rois.size(); i++) {
                for (int j = i + 1; j < rois.size(); j++) {
                    double a = scales.get(i), b = scales.get(j);
                    if (rois.get(i).intersection(rois.get(j)) > 0 && Math.max(a, b) / Math.min(a, b) < 1.25) {
                        BoundingBox p = rois.get(i), q = rois.get(j);
                        rois.set(i, BoundingBox.fromCorners(Math.min(p.x(), q.x()), Math.min(p.y(), q.y()),
                                Math.max(p.right(), q.right()), Math.max(p.bottom(), q.bottom())));
                        scales.set(i, Math.max(a, b));
                        rois.remove(j);
                        scales.remove(j);
                        merged = true;
                        break outer;
                    }
                }
            }
        }
    }

    @Override
    public void close() {
        crop.release(); scaled.release(); padded.release();
    }
}

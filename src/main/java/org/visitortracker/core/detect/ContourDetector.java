package org.visitortracker.core.detect;

import org.opencv.core.Mat;
import org.opencv.core.MatOfPoint;
import org.opencv.core.Rect;
import org.opencv.imgproc.Imgproc;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;

import java.util.ArrayList;
import java.util.List;

/**
 * The control agent's core as in the paper: outer contours of the foreground mask (OpenCV's
 * {@code findContours}, S. Suzuki and K. Abe, "Topological structural analysis of digitized binary images
 * by border following", CVGIP 1985), each contour of at least {@code minArea} pixels giving one box.
 * Groups walking together come out as one box and a body cut by an occluder as two; the ground-plane
 * detector addresses both.
 */
public final class ContourDetector {
    private final double minArea;

    public ContourDetector(DetectorConfig cfg) {
        this(cfg.minArea());
    }

    public ContourDetector(double minArea) {
        this.minArea = minArea;
    }

    public List<Detection> detect(int frame, Mat mask) {
        List<MatOfPoint> contours = new ArrayList<>();
        Mat hierarchy = new Mat();
        // findContours does not modify its input since OpenCV 3.2
        Imgproc.findContours(mask, contours, hierarchy, Imgproc.RETR_EXTERNAL, Imgproc.CHAIN_APPROX_SIMPLE);
        hierarchy.release();
        List<Detection> out = new ArrayList<>();
        for (MatOfPoint c : contours) {
            double area = Imgproc.contourArea(c);
            if (area >= minArea) {
                Rect r = Imgproc.boundingRect(c);
                out.add(new Detection(frame, new BoundingBox(r.x, r.y, r.width, r.height), 1.0));
            }
            c.release();
        }
        return out;
    }
}

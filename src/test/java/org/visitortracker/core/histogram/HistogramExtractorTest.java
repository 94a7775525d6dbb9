package org.visitortracker.core.histogram;

import org.junit.jupiter.api.Test;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfFloat;
import org.opencv.core.MatOfInt;
import org.opencv.core.Point;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;
import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.cv.OpenCv;

import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class HistogramExtractorTest {
    static {
        OpenCv.load();
    }

    /** The paper's whole-box histogram, no shrink: comparable with OpenCV's calcHist of the same pixels. */
    private static final HistogramConfig NO_SHRINK = HistogramConfig.from(Settings.of(Map.of("histogram.shrink", "0", "histogram.parts", "1")));

    private static Mat randomImage(int seed) {
        Core.setRNGSeed(seed);
        Mat m = new Mat(120, 80, CvType.CV_8UC3);
        Core.randu(m, 0, 256);
        return m;
    }

    /** The OpenCV tutorial's histogram: calcHist over H, S with 16x16 bins, then compareHist. */
    private static Mat opencvHist(Mat bgr, Mat mask) {
        Mat hist = countHist(bgr, mask);
        Core.normalize(hist, hist, 0, 1, Core.NORM_MINMAX);
        return hist;
    }

    @Test
    void correlationMatchesOpenCvCompareHist() {
        try (HistogramExtractor ex = new HistogramExtractor(NO_SHRINK)) {
            for (int seed = 1; seed <= 5; seed++) {
                Mat a = randomImage(seed), b = randomImage(seed + 100);
                // some structure so the correlation is not near 0
                Imgproc.rectangle(b, new Point(0, 0), new Point(50, 60), new Scalar(10 * seed, 200, 30), -1);
                Imgproc.rectangle(a, new Point(0, 0), new Point(40, 70), new Scalar(10 * seed, 190, 40), -1);
                BoundingBox all = new BoundingBox(0, 0, 80, 120);
                ColorHistogram ha = ex.extract(a, all, null), hb = ex.extract(b, all, null);
                double expected = Imgproc.compareHist(opencvHist(a, null), opencvHist(b, null), Imgproc.HISTCMP_CORREL);
                assertEquals(expected, ha.correlation(hb), 1e-5, "seed " + seed);
                assertEquals(256, ha.size());
                double sum = 0;
                for (float v : ha.bins()) sum += v;
                assertEquals(1, sum, 1e-4);
            }
        }
    }

    @Test
    void maskKeepsOnlyTheObjectsPixels() {
        Mat frame = new Mat(100, 100, CvType.CV_8UC3, new Scalar(200, 50, 50));         // blue-ish background
        Imgproc.rectangle(frame, new Point(30, 20), new Point(59, 89), new Scalar(20, 20, 220), -1); // red person
        Mat mask = Mat.zeros(100, 100, CvType.CV_8UC1);
        Imgproc.rectangle(mask, new Point(30, 20), new Point(59, 89), new Scalar(255), -1);
        BoundingBox box = new BoundingBox(20, 10, 50, 90);
        try (HistogramExtractor ex = new HistogramExtractor(NO_SHRINK)) {
            ColorHistogram masked = ex.extract(frame, box, mask);
            ColorHistogram person = ex.extract(frame, new BoundingBox(30, 20, 30, 70), null);
            assertEquals(1.0, masked.correlation(person), 1e-6);
            ColorHistogram unmasked = ex.extract(frame, box, null);
            assertTrue(unmasked.correlation(person) < 0.99);
            // the same through the whole-frame path, against OpenCV with the same mask
            List<ColorHistogram> hs = ex.extractAll(frame, List.of(new Detection(1, box, 1),
                    new Detection(1, new BoundingBox(500, 500, 10, 10), 1)), mask);
            assertEquals(masked, hs.get(0));
            assertNull(hs.get(1), "a box outside the frame has no histogram");
            Mat sub = frame.submat(new Rect(20, 10, 50, 90)), subMask = mask.submat(new Rect(20, 10, 50, 90));
            Mat ref = opencvHist(sub, subMask);
            Mat refPerson = opencvHist(frame.submat(new Rect(30, 20, 30, 70)), null);
            assertEquals(Imgproc.compareHist(ref, refPerson, Imgproc.HISTCMP_CORREL), masked.correlation(person), 1e-6);
        }
    }

    @Test
    void binsAreConfigurable() {
        HistogramConfig cfg = HistogramConfig.from(Settings.of(Map.of("histogram.hueBins", "30", "histogram.saturationBins", "8")));
        try (HistogramExtractor ex = new HistogramExtractor(cfg)) {
            ColorHistogram h = ex.extract(randomImage(3), new BoundingBox(0, 0, 80, 120), null);
            assertNotNull(h);
            assertEquals(2 * 240, h.size(), "torso and legs");
        }
        assertEquals("histogram.parts", assertThrows(ConfigException.class,
                () -> HistogramConfig.from(Settings.of(Map.of("histogram.parts", "3")))).key());
        assertEquals("histogram.legsFrom", assertThrows(ConfigException.class,
                () -> HistogramConfig.from(Settings.of(Map.of("histogram.headFraction", "0.3", "histogram.legsFrom", "0.25")))).key());
        ConfigException e = assertThrows(ConfigException.class, () -> HistogramConfig.from(Settings.of(Map.of("histogram.hueBins", "0"))));
        assertEquals("histogram.hueBins", e.key());
    }

    /** A person 40 x 100 px: torso (rows 15-49) in one BGR colour, legs (rows 50-99) in another, head grey. */
    private static Mat person(Scalar torso, Scalar legs) {
        Mat m = new Mat(100, 40, CvType.CV_8UC3, new Scalar(128, 128, 128));
        Imgproc.rectangle(m, new Point(0, 15), new Point(39, 49), torso, -1);
        Imgproc.rectangle(m, new Point(0, 50), new Point(39, 99), legs, -1);
        return m;
    }

    @Test
    void torsoAndLegsTellApartWhatOneHistogramCannot() {
        Scalar red = new Scalar(20, 20, 220), blue = new Scalar(220, 40, 20);
        // same colours, swapped between torso and legs; torso and legs the same share of the box
        Mat a = person(red, blue), b = new Mat(100, 40, CvType.CV_8UC3, new Scalar(128, 128, 128));
        Imgproc.rectangle(b, new Point(0, 15), new Point(39, 49), blue, -1);
        Imgproc.rectangle(b, new Point(0, 50), new Point(39, 84), red, -1);
        Imgproc.rectangle(b, new Point(0, 85), new Point(39, 99), blue, -1);
        BoundingBox all = new BoundingBox(0, 0, 40, 100);
        HistogramConfig parts = HistogramConfig.from(Settings.of(Map.of("histogram.shrink", "0")));
        assertEquals(2, parts.parts(), "default");
        try (HistogramExtractor whole = new HistogramExtractor(NO_SHRINK); HistogramExtractor split = new HistogramExtractor(parts)) {
            ColorHistogram wa = whole.extract(a, all, null), wb = whole.extract(b, all, null);
            ColorHistogram pa = split.extract(a, all, null), pb = split.extract(b, all, null);
            assertTrue(wa.bhattacharyya(wb) > 0.95, "one histogram sees the same colours: " + wa.bhattacharyya(wb));
            assertTrue(pa.bhattacharyya(pb) < 0.75, "torso and legs differ: " + pa.bhattacharyya(pb));
            assertEquals(512, pa.size());
            double torso = 0, legs = 0;
            for (int i = 0; i < 256; i++) { torso += pa.bin(i); legs += pa.bin(256 + i); }
            assertEquals(0.5, torso, 1e-5);
            assertEquals(0.5, legs, 1e-5);
            // the head's grey is left out: the torso part is red alone, so it equals a red-only histogram
            ColorHistogram redOnly = whole.extract(new Mat(10, 10, CvType.CV_8UC3, red), new BoundingBox(0, 0, 10, 10), null);
            for (int i = 0; i < 256; i++) assertEquals(redOnly.bin(i) / 2, pa.bin(i), 1e-6);
        }
    }

    /** calcHist's counts over H, S, 16 x 16 bins (within {@code mask} when given), not normalised. */
    private static Mat countHist(Mat bgr, Mat mask) {
        Mat hsv = new Mat(), hist = new Mat();
        Imgproc.cvtColor(bgr, hsv, Imgproc.COLOR_BGR2HSV);
        Imgproc.calcHist(List.of(hsv), new MatOfInt(0, 1), mask == null ? new Mat() : mask, hist,
                new MatOfInt(16, 16), new MatOfFloat(0f, 180f, 0f, 256f), false);
        return hist;
    }

    @Test
    void bhattacharyyaMatchesOpenCv() {
        try (HistogramExtractor ex = new HistogramExtractor(NO_SHRINK)) {
            for (int seed = 1; seed <= 5; seed++) {
                Mat a = randomImage(seed), b = randomImage(seed + 50);
                Imgproc.rectangle(a, new Point(0, 0), new Point(40, 70), new Scalar(10 * seed, 190, 40), -1);
                BoundingBox all = new BoundingBox(0, 0, 80, 120);
                double d = Imgproc.compareHist(countHist(a, null), countHist(b, null), Imgproc.HISTCMP_BHATTACHARYYA);
                // OpenCV's distance is sqrt(1 - coefficient), on any scale of the histograms (not a min-max shift)
                assertEquals(1 - d * d, ex.extract(a, all, null).bhattacharyya(ex.extract(b, all, null)), 1e-5, "seed " + seed);
            }
            ColorHistogram h = ex.extract(randomImage(9), new BoundingBox(0, 0, 80, 120), null);
            assertEquals(1.0, h.bhattacharyya(h), 1e-9);
        }
    }
}

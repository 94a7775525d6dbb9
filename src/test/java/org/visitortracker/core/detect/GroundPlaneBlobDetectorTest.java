package org.visitortracker.core.detect;

import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.visitortracker.core.geometry.Calibration;
import org.visitortracker.core.geometry.Homography;
import org.visitortracker.core.geometry.PersonSizeModel;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;
import org.visitortracker.cv.OpenCv;

import java.util.Comparator;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class GroundPlaneBlobDetectorTest {
    // 50 px per metre everywhere: a 1.7 m x 0.6 m person is 85 x 30 px wherever they stand
    static final Homography FLAT = new Homography(new double[]{0.02, 0, 0, 0, 0.02, 0, 0, 0, 1});
    static final PersonSizeModel SIZE = new PersonSizeModel(FLAT, 1.7, 0.6);

    private static Mat mask(Rect... people) {
        OpenCv.load();
        Mat m = Mat.zeros(300, 400, CvType.CV_8UC1);
        for (Rect r : people) SyntheticScene.person(m, r, new Scalar(255));
        return m;
    }

    private static List<Detection> detect(Mat m) {
        List<Detection> d = new GroundPlaneBlobDetector(DetectorConfig.defaults(), SIZE).detect(1, m);
        return d.stream().sorted(Comparator.comparingDouble(x -> x.box().x())).toList();
    }

    @Test
    void aPersonGetsTheExpectedBoxAtTheirFeet() {
        List<Detection> d = detect(mask(new Rect(100, 100, 28, 80)));
        assertEquals(1, d.size());
        BoundingBox b = d.get(0).box();
        assertEquals(114, b.footX(), 1e-9);
        assertEquals(180, b.footY(), 1e-9);
        assertEquals(85, b.height(), 1e-6);
        assertEquals(30, b.width(), 1e-6);
    }

    @Test
    void aGroupSideBySideIsSplitAtTheGaps() {
        // three people touching, with narrow waists between them (column projection minima)
        Mat m = mask(new Rect(50, 100, 30, 85), new Rect(80, 140, 4, 45), new Rect(84, 100, 30, 85),
                new Rect(114, 140, 4, 45), new Rect(118, 100, 30, 85));
        List<Detection> d = detect(m);
        assertEquals(3, d.size(), d.toString());
        assertEquals(65, d.get(0).box().footX(), 4);
        assertEquals(99, d.get(1).box().footX(), 4);
        assertEquals(133, d.get(2).box().footX(), 4);
    }

    @Test
    void fragmentsOfOneBodyAreMerged() {
        // a body cut in two by a thin occluder (a lamp post): left and right halves
        List<Detection> d = detect(mask(new Rect(200, 100, 13, 85), new Rect(216, 100, 13, 85)));
        assertEquals(1, d.size(), d.toString());
        assertEquals(214.5, d.get(0).box().footX(), 1e-9);
    }

    @Test
    void blobsTooSmallForAPersonAreDropped() {
        assertTrue(detect(mask(new Rect(300, 250, 20, 20))).isEmpty());
    }

    @Test
    void personBehindAnotherIsFoundFromTheTop() {
        // one region 1.9 expected heights tall: a near person and a far one whose head is the top
        List<Detection> d = detect(mask(new Rect(150, 40, 30, 162)));
        assertEquals(2, d.size(), d.toString());
    }

    @Test
    void groundPlaneMethodsNeedACalibration() {
        assertThrows(IllegalArgumentException.class, () -> Detectors.objects(DetectorConfig.defaults(), null));
        Calibration cal = new Calibration(FLAT, SIZE, null, "test");
        try (ObjectDetector o = Detectors.objects(DetectorConfig.defaults(), cal)) {
            Mat frame = Mat.zeros(300, 400, CvType.CV_8UC3);
            List<Detection> d = o.detect(3, frame, mask(new Rect(100, 100, 28, 80)));
            assertEquals(1, d.size());
            assertEquals(3, d.get(0).frame());
        }
    }
}

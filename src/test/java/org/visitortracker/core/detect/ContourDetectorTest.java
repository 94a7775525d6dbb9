package org.visitortracker.core.detect;

import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;
import org.visitortracker.cv.OpenCv;

import java.util.Comparator;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;

class ContourDetectorTest {

    @Test
    void oneBoxPerBlobAboveMinArea() {
        OpenCv.load();
        Mat mask = Mat.zeros(200, 300, CvType.CV_8UC1);
        SyntheticScene.person(mask, new Rect(10, 20, 30, 70), new Scalar(255));
        SyntheticScene.person(mask, new Rect(200, 50, 20, 60), new Scalar(255));
        SyntheticScene.person(mask, new Rect(100, 100, 5, 5), new Scalar(255)); // speckle: 25 px
        List<Detection> d = new ContourDetector(100).detect(7, mask);
        d = d.stream().sorted(Comparator.comparingDouble(x -> x.box().x())).toList();
        assertEquals(2, d.size());
        assertEquals(new BoundingBox(10, 20, 30, 70), d.get(0).box());
        assertEquals(new BoundingBox(200, 50, 20, 60), d.get(1).box());
        assertEquals(3, new ContourDetector(0).detect(7, mask).size());
    }
}

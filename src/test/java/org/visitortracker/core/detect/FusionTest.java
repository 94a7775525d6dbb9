package org.visitortracker.core.detect;

import org.junit.jupiter.api.Test;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;

class FusionTest {

    @Test
    void hogBoxesWinAndUncoveredBlobsAreAdded() {
        List<Detection> hog = List.of(new Detection(1, new BoundingBox(100, 100, 30, 85), 1.2),
                new Detection(1, new BoundingBox(102, 101, 30, 85), 0.4));   // duplicate window: suppressed
        List<Detection> blobs = List.of(new Detection(1, new BoundingBox(101, 100, 30, 85), 0.9), // same person
                new Detection(1, new BoundingBox(300, 100, 30, 85), 0.8));  // HOG missed this one
        List<Detection> out = Detectors.fuse(blobs, hog, 0.4, 0.5, 0.5);
        assertEquals(2, out.size(), out.toString());
        assertEquals(Detectors.hogConfidence(1.2), out.get(0).confidence(), 1e-9);
        assertEquals(0.5, Detectors.hogConfidence(0), 1e-12);
        assertEquals(0.5, Detectors.hogConfidence(-1), 1e-12);
        assertEquals(300, out.get(1).box().x());
        assertEquals(0.4, out.get(1).confidence(), 1e-9);           // blob weight 0.5 x 0.8
    }

    @Test
    void aBlobMostlyCoveredBySeveralHogBoxesIsNotAnExtraPerson() {
        // a group blob box between two HOG people, overlapping each by IoU < nmsIou but covered > 50 % in all
        List<Detection> hog = List.of(new Detection(1, new BoundingBox(100, 100, 30, 85), 1),
                new Detection(1, new BoundingBox(125, 100, 30, 85), 1));
        List<Detection> blobs = List.of(new Detection(1, new BoundingBox(112, 100, 30, 85), 1));
        assertEquals(2, Detectors.fuse(blobs, hog, 0.7, 0.5, 0.5).size());
    }

    @Test
    void overlappingCropsAtTheSameDistanceAreScannedOnce() {
        List<BoundingBox> rois = new ArrayList<>(List.of(new BoundingBox(0, 0, 50, 100), new BoundingBox(40, 0, 50, 100),
                new BoundingBox(45, 10, 20, 40)));
        List<Double> scales = new ArrayList<>(List.of(1.0, 1.1, 2.0)); // the third is a far person: kept apart
        HogRegionDetector.mergeOverlapping(rois, scales);
        assertEquals(2, rois.size());
        assertEquals(new BoundingBox(0, 0, 90, 100), rois.get(0));
        assertEquals(1.1, scales.get(0));
    }
}
